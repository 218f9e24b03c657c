#include "reference/exact_cgal.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace hairlod::exact {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;

K::Point_3 point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// x within [-lo, hi] * |n|, for lo, hi >= 0, with |n|^2 = n2: compared by sign and squares.
bool within_band(const FT& x, const FT& n2, double lo, double hi) {
  if (x >= 0) return x * x <= FT(hi) * FT(hi) * n2;
  return x * x <= FT(lo) * FT(lo) * n2;
}

}  // namespace

bool segment_intersects_box(const Segment3& s, const Box3& box) {
  const K::Iso_cuboid_3 cuboid(point(box.min), point(box.max));
  if (s.a == s.b) return CGAL::do_intersect(point(s.a), cuboid);
  return CGAL::do_intersect(K::Segment_3(point(s.a), point(s.b)), cuboid);
}

bool point_in_triangle_shell(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c, const ShellParams& shell) {
  const K::Point_3 P = point(p), A = point(a), B = point(b), C = point(c);
  const K::Vector_3 n = CGAL::cross_product(B - A, C - A);
  if (!within_band(n * (P - A), n.squared_length(), shell.thickness_m, shell.tolerance_m)) return false;
  const K::Point_3 v[3] = {A, B, C};
  for (int k = 0; k < 3; ++k) {
    const K::Vector_3 m = CGAL::cross_product(n, v[(k + 1) % 3] - v[k]);
    if (m * (P - v[k]) < 0) return false;
  }
  return true;
}

bool segment_intersects_triangle(const Segment3& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c) {
  const K::Triangle_3 t(point(a), point(b), point(c));
  if (s.a == s.b) return CGAL::do_intersect(point(s.a), t);
  return CGAL::do_intersect(K::Segment_3(point(s.a), point(s.b)), t);
}

double segment_squared_distance(const Segment3& s, const Segment3& t) {
  const K::Point_3 sa = point(s.a), sb = point(s.b), ta = point(t.a), tb = point(t.b);
  FT d;
  if (s.a == s.b && t.a == t.b) d = CGAL::squared_distance(sa, ta);
  else if (s.a == s.b) d = CGAL::squared_distance(sa, K::Segment_3(ta, tb));
  else if (t.a == t.b) d = CGAL::squared_distance(ta, K::Segment_3(sa, sb));
  else d = CGAL::squared_distance(K::Segment_3(sa, sb), K::Segment_3(ta, tb));
  // Round the exact value: to_double on a lazy number may return its interval
  // approximation (within 1e-5 relative), 2e-12 m off at 10 km (measured).
  return CGAL::to_double(CGAL::exact(d));
}

}  // namespace hairlod::exact
