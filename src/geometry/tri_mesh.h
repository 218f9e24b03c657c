#pragma once
// A triangle mesh as plain arrays: what import produces and every later stage
// consumes. Units are metres and the frame is the head frame (+Y up, +Z
// front) once import has run.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products everywhere a mesh is used
#include <string>
#include <vector>

namespace hairlod {

// A named part of the source file (an assimp mesh: OBJ group, material...).
struct MeshPart {
  std::string name;
  std::string material;
};

struct TriMesh {
  std::vector<Eigen::Vector3d> vertices;  // #V positions
  std::vector<Eigen::Vector3i> faces;     // #F vertex indices, counter-clockwise seen from outside
  std::vector<Eigen::Vector2f> corner_uv; // 3*#F texture coordinates (face f corner k at 3f+k), or empty
  std::vector<int> face_part;             // #F index into parts, or empty
  std::vector<MeshPart> parts;
};

// Axis-aligned bounds of the vertices; min > max for an empty mesh.
struct Bounds3 {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
  Eigen::Vector3d extent() const { return max - min; }
};

inline Bounds3 bounds(const std::vector<Eigen::Vector3d>& points) {
  Bounds3 b;
  for (const auto& p : points) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  return b;
}

}  // namespace hairlod
