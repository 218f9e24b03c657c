#pragma once
// Closest point of a triangle to a point, by Voronoi regions (Ericson,
// Real-Time Collision Detection, 5.1.5), with the feature it lies on.
#include <Eigen/Core>
#include <algorithm>
#include <limits>

#include "geometry/tri_mesh.h"

namespace hairlod {

// Nearest feature of a triangle: corner k (0..2), edge k from corner k to
// k + 1 (3..5), or the face itself (6).
inline constexpr int kEdge = 3, kFace = 6;

struct Closest {
  Eigen::Vector3d point;
  int feature = kFace;
};

// Closest point of triangle (a, b, c) to p by Voronoi regions (Ericson,
// Real-Time Collision Detection, 5.1.5).
inline Closest closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + d1 / (d1 - d3) * ab, kEdge + 0};
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + d2 / (d2 - d6) * ac, kEdge + 2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return {b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b), kEdge + 1};
  const double denom = 1 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), kFace};
}

// Distance from p to the nearest face of m, face by face (for a few points).
inline double distance_to_mesh(const TriMesh& m, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.faces)
    best = std::min(best, (p - closest_on_triangle(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]).point).norm());
  return best;
}

}  // namespace hairlod
