#pragma once
// Small meshes with known answers for tests.
#include "geometry/tri_mesh.h"

namespace hairlod::test {

// Unit cube [0,1]^3, 8 vertices, 12 outward triangles.
inline TriMesh cube(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  TriMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.push_back(Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1) + offset);
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// Appends b to a (indices shifted).
inline TriMesh join(TriMesh a, const TriMesh& b) {
  const int base = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.faces) a.faces.push_back(f + Eigen::Vector3i::Constant(base));
  return a;
}

// Every face gets its own three vertices, as assimp delivers a mesh split at seams.
inline TriMesh split_at_every_edge(const TriMesh& in) {
  TriMesh m;
  for (const auto& f : in.faces) {
    const int base = static_cast<int>(m.vertices.size());
    for (int k = 0; k < 3; ++k) m.vertices.push_back(in.vertices[f[k]]);
    m.faces.emplace_back(base, base + 1, base + 2);
  }
  return m;
}

}  // namespace hairlod::test
