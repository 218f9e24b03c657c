#pragma once
// Scalp meshes and query points shared by the collision tests.
#include <random>
#include <vector>

#include "geometry/tri_mesh.h"
#include "scalp_tools/preprocess.h"
#include "support/test_paths.h"

namespace hairlod::test {

// The synthetic head's remeshed scalp in metres (the default preprocess),
// made once per test binary.
inline const TriMesh& remeshed_synthetic_scalp() {
  static const TriMesh scalp = [] {
    PreprocessRequest req;
    req.import.path = synthetic_head_obj();
    return preprocess(req).remeshed.mesh;
  }();
  return scalp;
}

// Square [0, side]^2 in the plane z = 0 of n x n squares, two triangles
// each, counter-clockwise seen from +Z (outward normal +Z).
inline TriMesh flat_patch(double side, int n) {
  TriMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.emplace_back(side * i / n, side * j / n, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = j * (n + 1) + i;
      m.faces.emplace_back(v, v + 1, v + n + 2);
      m.faces.emplace_back(v, v + n + 2, v + n + 1);
    }
  return m;
}

// Seeded points within `max_offset` (metres) of the scalp along the face
// normals, uniform over faces (not area).
inline std::vector<Eigen::Vector3d> near_scalp(const TriMesh& scalp, int n, unsigned seed, double max_offset = 0.004) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> face(0, static_cast<int>(scalp.faces.size()) - 1);
  std::uniform_real_distribution<double> u(0, 1), offset(-max_offset, max_offset);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const auto& t = scalp.faces[face(rng)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d &p0 = scalp.vertices[t[0]], &p1 = scalp.vertices[t[1]], &p2 = scalp.vertices[t[2]];
    const Eigen::Vector3d normal = (p1 - p0).cross(p2 - p0).normalized();
    out.push_back(p0 + a * (p1 - p0) + b * (p2 - p0) + offset(rng) * normal);
  }
  return out;
}

}  // namespace hairlod::test
