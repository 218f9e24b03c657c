#pragma once
// The paper's two-step triangle test (point_scalp.h), shared by every
// collider that gives the shell answer (point_scalp, rough rectangles' face
// naming, swept):
//   s = n . p - c                   (n unit outward normal, c = n . a)
//   hit <=> -thickness - slack <= s <= tolerance + slack
//           and m_k . (p - v_k) >= -slack |m_k|, k = 0..2
// with m_k = n x (v_{k+1} - v_k) the inward edge-plane normals and
// slack = kEdgeSlack * max(1, |p|_inf), a few ulps of the coordinates. It
// closes the cracks rounding opens: without it a point exactly on an edge or
// a vertex could fall outside every face around it (the collision study
// measured 50 of 1000 such points missed) and a point exactly on the surface
// could land "in front" of it (1608 of 60256 with nothing allowed in front).
// Rounding can now only turn a miss within ulps of the shell into a hit.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>

#include "collision/point_scalp.h"

namespace hairlod {

inline constexpr double kEdgeSlack = 1e-15;

struct TrianglePlanes {
  Eigen::Vector3d n;     // outward unit normal
  double c = 0;          // n . a
  Eigen::Vector3d v[3];  // the vertices
  Eigen::Vector3d m[3];  // inward edge-plane normals n x (v_{k+1} - v_k)
  double m_norm[3] = {0, 0, 0};
};

inline TrianglePlanes triangle_planes(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  TrianglePlanes t;
  t.n = (b - a).cross(c - a).normalized();
  t.c = t.n.dot(a);
  t.v[0] = a, t.v[1] = b, t.v[2] = c;
  for (int k = 0; k < 3; ++k) {
    t.m[k] = t.n.cross(t.v[(k + 1) % 3] - t.v[k]);  // points into a counter-clockwise face
    t.m_norm[k] = t.m[k].norm();
  }
  return t;
}

// The slack for queries at p.
inline double edge_slack(const Eigen::Vector3d& p) { return kEdgeSlack * std::max(1.0, p.cwiseAbs().maxCoeff()); }

// The signed plane distance s = n . p - c.
inline double plane_side(const TrianglePlanes& t, const Eigen::Vector3d& p) { return t.n.dot(p) - t.c; }

// Step (2): inside the three inward edge planes, up to slack = edge_slack(p).
inline bool inside_edge_planes(const TrianglePlanes& t, const Eigen::Vector3d& p, double slack) {
  for (int k = 0; k < 3; ++k)
    if (t.m[k].dot(p - t.v[k]) < -slack * t.m_norm[k]) return false;
  return true;
}
inline bool inside_edge_planes(const TrianglePlanes& t, const Eigen::Vector3d& p) {
  return inside_edge_planes(t, p, edge_slack(p));
}

// Whether p, at plane side s = plane_side(t, p), is in the triangle's shell;
// slack = edge_slack(p).
inline bool in_triangle_shell(const TrianglePlanes& t, const Eigen::Vector3d& p, double s, double slack,
                              const ShellParams& shell) {
  if (s < -shell.thickness_m - slack || s > shell.tolerance_m + slack) return false;
  return inside_edge_planes(t, p, slack);
}

// Whether p is in the triangle's shell; s receives the signed plane distance.
inline bool in_triangle_shell(const TrianglePlanes& t, const Eigen::Vector3d& p, const ShellParams& shell, double& s) {
  s = plane_side(t, p);
  return in_triangle_shell(t, p, s, edge_slack(p), shell);
}

}  // namespace hairlod
