#include "geometry/vertex_normals.h"

namespace hairlod {

std::vector<Eigen::Vector3d> vertex_normals(const TriMesh& mesh) {
  std::vector<Eigen::Vector3d> n(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d fn = (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
    for (int k = 0; k < 3; ++k) n[f[k]] += fn;  // |fn| = twice the face's area
  }
  for (auto& v : n)
    if (v.norm() > 0) v.normalize();
  return n;
}

}  // namespace hairlod
