#pragma once
// Segment p -> q against triangle (a, b, c), touching counts as contact; a
// zero-length segment is a point. Header-only, the narrow phase of the
// swept collider (swept_point_scalp.h). Formulation by signed volumes
// (orientation tests) rather than Moller-Trumbore's divisions:
//   plane sides   sp = n . p - c0, sq = n . q - c0   (plane_side,
//                 triangle_planes.h); same strict sign -> no contact
//   edge sides    e_uv = d . ((u - p) x (v - p)),  d = q - p  (Plucker-style
//                 side of the line pq relative to edge uv)
//                 contact <=> e_ab, e_bc, e_ca all >= 0 or all <= 0
//   coplanar      |sp|, |sq| within the plane's rounding (edge_slack): the
//                 same questions in 2D, dropping n's largest axis.
// Why no gaps:
//   - e_uv for a shared edge is computed from the same two vertices and p in
//     the neighbouring triangle with u and v swapped, and fl(x y - z w) =
//     -fl(z w - x y), so the two signs are exact negatives: a line through a
//     shared edge cannot slip between its two triangles.
//   - The plane sides are the shell test's own s (point_scalp.h, same
//     arithmetic), so an end just behind the surface is either in the shell
//     or, by the same rounding, in front and the path crosses: the crossing
//     and shell tests of one face leave no gap between them.
// The remaining rounding (one product of three differences per edge test,
// one dot product per side) can flip an answer only within a few hundred
// ulps of the coordinates of a decision boundary (touching, grazing, through
// an edge); tests measure that band against exact CGAL
// (reference/exact_cgal.h).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>

#include "collision/triangle_planes.h"

namespace hairlod {

namespace detail {

inline double orient2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
}

// 2D: first t in [0, 1] where p + t (q - p) touches segment (u, v), or -1.
inline double segment_segment_contact_2d(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& u,
                                         const Eigen::Vector2d& v) {
  const double o1 = orient2(u, v, p), o2 = orient2(u, v, q);
  const double o3 = orient2(p, q, u), o4 = orient2(p, q, v);
  if ((o1 > 0 && o2 > 0) || (o1 < 0 && o2 < 0) || (o3 > 0 && o4 > 0) || (o3 < 0 && o4 < 0)) return -1;
  if (o1 != o2) return std::clamp(o1 / (o1 - o2), 0.0, 1.0);
  // Collinear (o1 = o2 = 0): overlap of the parameter intervals along d.
  const Eigen::Vector2d d = q - p;
  const double dd = d.squaredNorm();
  if (dd == 0) return (u - p).dot(v - p) <= 0 ? 0.0 : -1.0;
  const double tu = (u - p).dot(d) / dd, tv = (v - p).dot(d) / dd;
  const double lo = std::max(0.0, std::min(tu, tv)), hi = std::min(1.0, std::max(tu, tv));
  return lo <= hi ? lo : -1.0;
}

// Coplanar case: project onto the plane of the two axes other than n's largest.
inline double coplanar_contact(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& n) {
  int drop = 0;
  n.cwiseAbs().maxCoeff(&drop);
  const int i = (drop + 1) % 3, j = (drop + 2) % 3;
  const auto flat = [&](const Eigen::Vector3d& x) { return Eigen::Vector2d(x[i], x[j]); };
  const Eigen::Vector2d p2 = flat(p), q2 = flat(q), v[3] = {flat(a), flat(b), flat(c)};
  const auto inside = [&](const Eigen::Vector2d& x) {
    const double o0 = orient2(v[0], v[1], x), o1 = orient2(v[1], v[2], x), o2 = orient2(v[2], v[0], x);
    return (o0 >= 0 && o1 >= 0 && o2 >= 0) || (o0 <= 0 && o1 <= 0 && o2 <= 0);
  };
  if (inside(p2)) return 0;
  double first = -1;
  for (int k = 0; k < 3; ++k) {
    const double t = segment_segment_contact_2d(p2, q2, v[k], v[(k + 1) % 3]);
    if (t >= 0 && (first < 0 || t < first)) first = t;
  }
  return first;
}

}  // namespace detail

// First contact parameter t in [0, 1] (contact at p + t (q - p)), or -1 for
// none, given the plane sides sp = plane_side(planes, p), sq = plane_side(planes, q).
inline double segment_triangle_contact(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const TrianglePlanes& planes,
                                       double sp, double sq) {
  const Eigen::Vector3d &a = planes.v[0], &b = planes.v[1], &c = planes.v[2];
  // Both ends on the plane to within its rounding (edge_slack): the edge
  // sides below are then products of rounding noise, so the question is
  // asked in 2D. (Without this a segment 1e-17 m off the plane and 0.26 mm
  // beside the triangle was reported touching it.)
  if (std::abs(sp) <= edge_slack(p) && std::abs(sq) <= edge_slack(q))
    return detail::coplanar_contact(p, q, a, b, c, planes.n);
  if ((sp > 0 && sq > 0) || (sp < 0 && sq < 0)) return -1;
  const Eigen::Vector3d d = q - p, A = a - p, B = b - p, C = c - p;
  const double eab = d.dot(A.cross(B)), ebc = d.dot(B.cross(C)), eca = d.dot(C.cross(A));
  if (!((eab >= 0 && ebc >= 0 && eca >= 0) || (eab <= 0 && ebc <= 0 && eca <= 0))) return -1;
  return std::clamp(sp / (sp - sq), 0.0, 1.0);  // sp != sq: not both (near) zero, not of one strict sign
}

// The same for planes = triangle_planes(a, b, c) (nonzero area).
inline double segment_triangle_contact(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const TrianglePlanes& planes) {
  return segment_triangle_contact(p, q, planes, plane_side(planes, p), plane_side(planes, q));
}

}  // namespace hairlod
