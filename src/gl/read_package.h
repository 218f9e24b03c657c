#pragma once
// A scalp package (scalp_tools preprocess) read back from DIR/head.glb: the
// head and scalp triangle meshes and the roots (position, normal, scalp
// face), in metres in the head frame. What the simulator and the collision
// study consume.
#include <filesystem>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct PackageRoots {
  std::vector<Eigen::Vector3d> position, normal;
  std::vector<int> face;  // index into the scalp's faces
  size_t size() const { return position.size(); }
};

struct Package {
  TriMesh head, scalp;
  PackageRoots roots;
};

// Throws Error naming the folder or file when it is not a package.
Package read_package(const std::filesystem::path& dir);

}  // namespace hairlod
