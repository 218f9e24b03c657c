#pragma once
// Area-uniform random points on a triangle mesh, with the face normal at
// each, seeded. The points are drawn per face index and barycentric
// coordinates, so a turned or scaled copy of the mesh gets the same points
// turned or scaled: anything computed from them is as equivariant as the
// computation itself.
#include <cstdint>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct SurfaceSamples {
  std::vector<Eigen::Vector3d> point;   // #S positions
  std::vector<Eigen::Vector3d> normal;  // #S unit face normals
  std::vector<int> face;                // #S face of each point
  double area = 0;                      // total area of the faces sampled
};

// `count` points on `faces` of `mesh` (all faces when empty). Faces of zero area are never drawn.
SurfaceSamples sample_surface_uniform(const TriMesh& mesh, const std::vector<int>& faces, int count,
                                      std::uint32_t seed = 1);

}  // namespace hairlod
