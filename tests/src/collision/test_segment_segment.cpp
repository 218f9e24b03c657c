// segment_distance against analytic answers and against the exact CGAL
// referee on seeded random pairs.
//
// Error bound, per pair: |d - d_exact| <= 8 eps S with eps = 2^-52 and
// S = |d1| + |d2| + |r| the pair's own size (d1, d2 the segments, r between
// their first endpoints). Why: the differences d1, d2, r of close inputs are
// exact; the closest-point parameters enter the distance only to second order
// at an interior minimum (and are exactly 0 or 1 on a clamped side), so what
// remains is the evaluation of |r + s d1 - t d2| (a few roundings of terms of
// size S) and the referee's own rounding of d_exact^2 to double. The bound
// holds 10 km from the origin (S does not grow with the offset) and for
// near-parallel pairs (the solver never forms a e - b^2; see
// segment_segment.cpp). The textbook form is printed beside it to show what
// that buys: its error grows like eps S / angle.
#include "collision/segment_segment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "reference/exact_cgal.h"

using namespace hairlod;
using Eigen::Vector3d;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

SegmentDistance dist(Vector3d a0, Vector3d a1, Vector3d b0, Vector3d b1) { return segment_distance({a0, a1}, {b0, b1}); }

// Ericson 5.1.9 verbatim (Gram determinant a e - b^2), for comparison only.
double textbook_distance(const Segment3& p, const Segment3& q) {
  const Vector3d d1 = p.b - p.a, d2 = q.b - q.a, r = p.a - q.a;
  const double a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r), c = d1.dot(r), b = d1.dot(d2);
  const double denom = a * e - b * b;
  double s = denom != 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
  else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
  return (r + s * d1 - t * d2).norm();
}

Vector3d unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Vector3d(g(rng), g(rng), g(rng)).normalized();
}

Segment3 centred(const Vector3d& c, const Vector3d& dir, double length) {
  return {c - 0.5 * length * dir, c + 0.5 * length * dir};
}

// Head scale: segments 1-5 mm long in a 5 cm box; every other pair has its
// second segment within 3 mm of the first, so interior minima are common.
std::pair<Segment3, Segment3> head_pair(std::mt19937& rng, int k) {
  std::uniform_real_distribution<double> box(0, 0.05), len(0.001, 0.005), near(-0.003, 0.003);
  const Vector3d ca(box(rng), box(rng), box(rng));
  const Vector3d cb = k % 2 ? Vector3d(box(rng), box(rng), box(rng)) : ca + Vector3d(near(rng), near(rng), near(rng));
  return {centred(ca, unit(rng), len(rng)), centred(cb, unit(rng), len(rng))};
}

// Near-parallel: b turned by 1e-6 .. 1e-3 rad from a, shifted along a by up
// to its length and sideways by 1 nm .. 1 mm (log-uniform), so they overlap,
// nearly touch, or pass end to end.
std::pair<Segment3, Segment3> near_parallel_pair(std::mt19937& rng) {
  std::uniform_real_distribution<double> box(0, 0.05), len(0.001, 0.005), u(-1, 1), log_angle(-6, -3),
      log_side(-9, -3);
  const Vector3d ca(box(rng), box(rng), box(rng)), da = unit(rng);
  const Vector3d axis = da.cross(unit(rng)).normalized(), side = da.cross(unit(rng)).normalized();
  const Vector3d db = Eigen::AngleAxisd(std::pow(10.0, log_angle(rng)), axis) * da;
  const double la = len(rng);
  const Vector3d cb = ca + u(rng) * la * da + std::pow(10.0, log_side(rng)) * side;
  return {centred(ca, da, la), centred(cb, db, len(rng))};
}

struct ErrorStats {
  double max_abs = 0, max_rel = 0, max_ulps_of_size = 0, textbook_max_abs = 0;
};

}  // namespace

TEST(SegmentSegment, ParallelAtAKnownDistance) {
  // Overlapping: any common abscissa is a closest pair, distance exactly 2.
  SegmentDistance d = dist({0, 0, 0}, {1, 0, 0}, {0.25, 2, 0}, {0.75, 2, 0});
  EXPECT_DOUBLE_EQ(d.distance, 2);
  EXPECT_DOUBLE_EQ(d.pa.x(), d.pb.x());
  EXPECT_GE(d.pa.x(), 0.25);
  EXPECT_LE(d.pa.x(), 0.75);
  // Antiparallel and past the end: a's end (1, 0, 0) meets b's end (2, 1, 0).
  d = dist({0, 0, 0}, {1, 0, 0}, {3, 1, 0}, {2, 1, 0});
  EXPECT_DOUBLE_EQ(d.distance, std::sqrt(2.0));
  EXPECT_EQ(d.s, 1);
  EXPECT_EQ(d.t, 1);
}

TEST(SegmentSegment, CollinearOverlappingAndDisjoint) {
  SegmentDistance d = dist({0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}, {2, 0, 0});
  EXPECT_EQ(d.distance, 0);
  EXPECT_EQ(d.pa, d.pb);
  EXPECT_GE(d.pa.x(), 0.5);
  EXPECT_LE(d.pa.x(), 1);
  d = dist({0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {1.5, 0, 0});
  EXPECT_EQ(d.distance, 0.5);
  EXPECT_EQ(d.s, 1);
  EXPECT_EQ(d.t, 1);
}

TEST(SegmentSegment, CrossingAtRightAnglesWithAnOffset) {
  SegmentDistance d = dist({-1, 0, 0}, {1, 0, 0}, {0.25, -1, 0.5}, {0.25, 1, 0.5});
  EXPECT_DOUBLE_EQ(d.distance, 0.5);
  EXPECT_DOUBLE_EQ(d.s, 0.625);
  EXPECT_DOUBLE_EQ(d.t, 0.5);
  EXPECT_TRUE(d.pa.isApprox(Vector3d(0.25, 0, 0)));
  EXPECT_TRUE(d.pb.isApprox(Vector3d(0.25, 0, 0.5)));
  // The lines cross beyond a's end: s clamps to 1, t stays interior.
  d = dist({-1, 0, 0}, {1, 0, 0}, {3, -1, 0.5}, {3, 1, 0.5});
  EXPECT_DOUBLE_EQ(d.distance, std::sqrt(4.25));
  EXPECT_EQ(d.s, 1);
  EXPECT_DOUBLE_EQ(d.t, 0.5);
}

TEST(SegmentSegment, ZeroLengthSegmentsArePoints) {
  SegmentDistance d = dist({0.5, 1, 0}, {0.5, 1, 0}, {0, 0, 0}, {1, 0, 0});
  EXPECT_DOUBLE_EQ(d.distance, 1);
  EXPECT_EQ(d.s, 0);
  EXPECT_DOUBLE_EQ(d.t, 0.5);
  d = dist({0, 0, 0}, {1, 0, 0}, {3, 4, 0}, {3, 4, 0});  // point beyond a's end
  EXPECT_DOUBLE_EQ(d.distance, std::sqrt(4.0 + 16.0));
  EXPECT_EQ(d.s, 1);
  EXPECT_EQ(d.t, 0);
  d = dist({1, 2, 3}, {1, 2, 3}, {4, 6, 3}, {4, 6, 3});
  EXPECT_DOUBLE_EQ(d.distance, 5);
  EXPECT_EQ(d.pa, Vector3d(1, 2, 3));
  EXPECT_EQ(d.pb, Vector3d(4, 6, 3));
}

TEST(SegmentSegment, IdenticalAndReversedSegments) {
  const Vector3d p(0.01, 0.02, 0.03), q(0.012, 0.019, 0.034);
  for (const SegmentDistance& d : {dist(p, q, p, q), dist(p, q, q, p)}) {
    EXPECT_EQ(d.distance, 0);
    EXPECT_EQ(d.pa, d.pb);
  }
}

TEST(SegmentSegment, AgreesWithExactCgalOnSeededPairs) {
  const Vector3d far(1e4, -1e4, 1e4);
  struct Set {
    std::string kind;
    Vector3d offset;
  };
  std::mt19937 rng(5);
  for (const Set& set : {Set{"head", Vector3d::Zero()}, Set{"head", far}, Set{"near_parallel", Vector3d::Zero()},
                         Set{"near_parallel", far}}) {
    ErrorStats st;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      auto [a, b] = set.kind == "head" ? head_pair(rng, k) : near_parallel_pair(rng);
      for (Segment3* s : {&a, &b}) s->a += set.offset, s->b += set.offset;
      const SegmentDistance d = segment_distance(a, b);
      const double exact = std::sqrt(exact::segment_squared_distance(a, b));
      const double size = (a.b - a.a).norm() + (b.b - b.a).norm() + (a.a - b.a).norm();
      const double err = std::abs(d.distance - exact);
      ASSERT_LE(err, 8 * kEps * size) << set.kind << " pair " << k << ": ours " << d.distance << ", exact " << exact;
      st.max_abs = std::max(st.max_abs, err);
      if (exact > 0) st.max_rel = std::max(st.max_rel, err / exact);
      st.max_ulps_of_size = std::max(st.max_ulps_of_size, err / (kEps * size));
      st.textbook_max_abs = std::max(st.textbook_max_abs, std::abs(textbook_distance(a, b) - exact));

      // The reported parameters and points describe the same closest pair.
      ASSERT_GE(d.s, 0);
      ASSERT_LE(d.s, 1);
      ASSERT_GE(d.t, 0);
      ASSERT_LE(d.t, 1);
      const double coord = 4 * kEps * (set.offset.cwiseAbs().maxCoeff() + 0.1);  // rounding of pa, pb themselves
      ASSERT_LE((d.pa - (a.a + d.s * (a.b - a.a))).cwiseAbs().maxCoeff(), coord);
      ASSERT_LE((d.pb - (b.a + d.t * (b.b - b.a))).cwiseAbs().maxCoeff(), coord);
      ASSERT_LE(std::abs((d.pa - d.pb).norm() - d.distance), 2 * coord + 8 * kEps * size);
    }
    std::printf(
        "segment-segment %-13s offset %-6g: %d pairs, max |d - exact| %.3g m, max relative %.3g, max %.2f eps S "
        "(bound 8); textbook Ericson max |d - exact| %.3g m\n",
        set.kind.c_str(), set.offset.x(), n, st.max_abs, st.max_rel, st.max_ulps_of_size, st.textbook_max_abs);
  }
}
