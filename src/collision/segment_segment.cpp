#include "collision/segment_segment.h"

#include <algorithm>

namespace hairlod {
namespace {

double clamp01(double x) { return std::min(std::max(x, 0.0), 1.0); }

// sin^2 of the angle between the segments below which they are treated as
// parallel: the rejection w (see below) is then rounding noise (each of its
// components carries an error of about eps |d1|, eps = 2^-52), and any s works.
constexpr double kParallelSin2 = 1e-30;

}  // namespace

// Ericson 5.1.9 with one change. With d1 = a.b - a.a, d2 = b.b - b.a and
// r = a.a - b.a, minimise |r + s d1 - t d2|^2 over [0, 1]^2:
//   t(s) = (r + s d1) . d2 / |d2|^2            (b's closest point to a(s))
//   s(t) = (t d2 - r) . d1 / |d1|^2            (a's closest point to b(t))
//   s_line = (b f - c e) / (a e - b^2)         (the lines' closest points)
// with a = d1.d1, b = d1.d2, c = d1.r, e = d2.d2, f = d2.r. The textbook
// denominator a e - b^2 = a e sin^2(angle) cancels catastrophically for
// near-parallel segments (relative error eps / sin^2). The same quantities
// come from the rejections of d1 and r from d2,
//   w = d1 - (b / e) d2,  r_perp = r - (f / e) d2,
//   s_line = -(r_perp . w) / (w . w)           (= the formula above),
// which lose only eps / sin; along the valley of near-parallel segments the
// distance changes by sin per unit of s, so the distance keeps an error of a
// few eps times the segments' size. Then Ericson's clamping: clamp s, take
// t(s); if t leaves [0, 1], clamp t and take the clamped s(t). That is the
// minimum of the convex quadratic over the square (the segment from any point
// of the square to the unconstrained minimum crosses the clamped edge).
//
// Every difference (d1, d2, r) is taken once from the inputs, and the distance
// is |r + s d1 - t d2|, not |pa - pb|: segments 10 km from the origin are as
// accurate as at the origin (the differences of close coordinates are exact).
SegmentDistance segment_distance(const Segment3& sa, const Segment3& sb) {
  const Eigen::Vector3d d1 = sa.b - sa.a, d2 = sb.b - sb.a, r = sa.a - sb.a;
  const double a = d1.squaredNorm(), e = d2.squaredNorm();
  double s = 0, t = 0;
  if (a == 0 || e == 0) [[unlikely]] {
    if (a != 0) s = clamp01(-d1.dot(r) / a);       // segment b is a point
    else if (e != 0) t = clamp01(d2.dot(r) / e);  // segment a is a point (two points: s = t = 0)
  } else {
    const double b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r), inv_e = 1 / e;
    const Eigen::Vector3d w = d1 - (b * inv_e) * d2;
    const double ww = w.squaredNorm();
    // The lines' closest s, clamped (0 if parallel); then t(s), clamped; if
    // the clamp moved t, s(t) = (t b - c) / a, clamped. Chosen without a
    // branch: which case holds is a coin toss for random pairs.
    const double s_line = ww > kParallelSin2 * a ? clamp01(-(r - (f * inv_e) * d2).dot(w) / ww) : 0.0;
    const double t_line = (b * s_line + f) * inv_e;
    t = clamp01(t_line);
    const double s_clamped = clamp01((t * b - c) / a);
    s = t == t_line ? s_line : s_clamped;
  }
  SegmentDistance out;
  out.s = s;
  out.t = t;
  out.pa = sa.a + s * d1;
  out.pb = sb.a + t * d2;
  out.distance = (r + s * d1 - t * d2).norm();
  return out;
}

}  // namespace hairlod
