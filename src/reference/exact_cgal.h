#pragma once
// The exact referee: answers computed with CGAL's exact kernel
// (Exact_predicates_exact_constructions_kernel, rational arithmetic), the
// ground truth where our methods and FCL disagree. Slow by design.
#include "collision/point_scalp.h"
#include "collision/segment_box.h"

namespace hairlod::exact {

// CGAL::do_intersect(Segment_3, Iso_cuboid_3); a zero-length segment is a point.
bool segment_intersects_box(const Segment3& s, const Box3& box);

// The paper's shell predicate (point_scalp.h) for triangle (a, b, c), without
// rounding: with N = (b - a) x (c - a) and s = N . (p - a),
//   -thickness |N| <= s <= tolerance |N|   (compared as squares, by sign)
//   (N x (v_{k+1} - v_k)) . (p - v_k) >= 0, k = 0..2.
bool point_in_triangle_shell(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c, const ShellParams& shell);

// CGAL::do_intersect(Segment_3, Triangle_3) (touching counts); a zero-length
// segment is a point. The referee of the continuous (swept) scalp test.
bool segment_intersects_triangle(const Segment3& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c);

// CGAL::squared_distance(Segment_3, Segment_3) in exact arithmetic, rounded
// to double at the end (zero-length segments are points).
double segment_squared_distance(const Segment3& s, const Segment3& t);

}  // namespace hairlod::exact
