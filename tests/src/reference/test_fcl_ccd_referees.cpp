// The FCL 0.7 and libccd referees against analytic answers and the exact CGAL
// referee. FCL and libccd decide with absolute tolerances, so near touching
// they may be wrong; the tests assert agreement only where the exact answer
// cannot flip within a stated band, and print what happens inside it (the
// study's "where FCL is wrong").
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "reference/ccd_referee.h"
#include "reference/exact_cgal.h"
#include "reference/fcl_referee.h"

using namespace hairlod;
using V = Eigen::Vector3d;

namespace {

const V kHead(0.03, 1.62, 0.05);        // queries at head height, not at the origin
const V kFar(1e4, 1e4, -1e4);           // 10 km along each axis
constexpr double kMm = 1e-3;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Box3 cube_at(const V& centre, double half) { return {centre - V::Constant(half), centre + V::Constant(half)}; }
Box3 grown(const Box3& b, double d) { return {b.min - V::Constant(d), b.max + V::Constant(d)}; }
Segment3 shifted(const Segment3& s, const V& o) { return {s.a + o, s.b + o}; }

// ---------------------------------------------------------------------------
// Segment-box.

// Band for segment-box: 1e-6 m. FCL's Capsule-Box is libccd MPR with
// mpr_tolerance = gjk_tolerance = 1e-6 in our millimetre frame, i.e. 1e-9 m:
// MPR may stop and answer wrongly only when the portal is within that of the
// Minkowski boundary. libccd's GJK compares squared distances to DBL_EPSILON
// (mm^2) after rounding of ~1e-12 mm^2, i.e. up to ~1e-9 m as well. The band
// is 1000x that, so an error outside it is a real defect.
constexpr double kSegmentBoxBand = 1e-6;

// The exact answer does not change when every face moves in or out by `band`.
bool robust(const Segment3& s, const Box3& box, double band, bool* truth) {
  const bool outer = exact::segment_intersects_box(s, grown(box, band));
  const bool inner = exact::segment_intersects_box(s, grown(box, -band));
  *truth = outer == inner ? outer : exact::segment_intersects_box(s, box);
  return outer == inner;
}

// Smallest decade 10^k (k = -14..-2) within which the exact answer flips.
// At 10 km the coordinates' spacing is 1.8e-12 m, so there the first decade
// that can show anything is 1e-12.
int flip_decade(const Segment3& s, const Box3& box) {
  for (int k = -14; k <= -2; ++k) {
    bool truth;
    if (!robust(s, box, std::pow(10.0, k), &truth)) return k;
  }
  return -1;
}

struct Query {
  Segment3 s;
  Box3 box;
};

// Uniform segments around random 1-5 cm boxes near kHead.
std::vector<Query> uniform_queries(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1), half(0.005, 0.025);
  std::vector<Query> out;
  for (int i = 0; i < n; ++i) {
    const V c = kHead + 0.05 * V(u(rng), u(rng), u(rng));
    const V h(half(rng), half(rng), half(rng));
    auto around = [&] { return V(c + 3 * h.cwiseProduct(V(u(rng), u(rng), u(rng)))); };
    Segment3 s{around(), around()};
    if (i % 20 == 0) s.b = s.a;  // some zero-length segments
    out.push_back({s, {c - h, c + h}});
  }
  return out;
}

// Segments near a supporting plane of the box at a face, edge or corner: the
// feature point q, an outward normal nu in its normal cone, a direction d
// perpendicular to nu, and the segment q + h nu +- L d with h = +-10^U(-12,-3) m
// (or 0: grazing). h > 0 misses, h < 0 cuts the feature, up to rounding.
std::vector<Query> near_touching_queries(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1), half(0.005, 0.025), len(0.002, 0.02), expo(-12, -3);
  std::uniform_int_distribution<int> active(1, 3), coin(0, 1);
  std::vector<Query> out;
  for (int i = 0; i < n; ++i) {
    const V c = kHead + 0.05 * V(u(rng), u(rng), u(rng));
    const V h(half(rng), half(rng), half(rng));
    const int k = active(rng);  // number of axes at their extreme: face 1, edge 2, corner 3
    V q, nu = V::Zero();
    for (int j = 0; j < 3; ++j) {
      if (j < k) {
        const double side = coin(rng) ? 1 : -1;
        q[j] = c[j] + side * h[j];
        nu[j] = side * (0.1 + unit(rng));
      } else {
        q[j] = c[j] + h[j] * u(rng);
      }
    }
    nu.normalize();
    const V d = nu.cross(V(u(rng), u(rng), u(rng))).normalized();
    const double off = i % 10 == 0 ? 0.0 : (coin(rng) ? 1 : -1) * std::pow(10.0, expo(rng));
    const V p = q + off * nu;
    Segment3 s{p - len(rng) * d, p + len(rng) * d};
    if (i % 20 == 1) s = {p, p};  // near-surface points
    out.push_back({s, {c - h, c + h}});
  }
  return out;
}

struct Tally {
  int robust = 0, robust_wrong = 0, band = 0, band_wrong = 0;
  int false_hits = 0, false_misses = 0;  // among the wrong answers
  std::vector<int> wrong_by_decade = std::vector<int>(13, 0);  // decades -14..-2
  void add(bool answer, bool truth, bool is_robust, const Query& q) {
    (is_robust ? robust : band) += 1;
    if (answer == truth) return;
    (is_robust ? robust_wrong : band_wrong) += 1;
    (answer ? false_hits : false_misses) += 1;
    const int k = flip_decade(q.s, q.box);
    if (k >= -14) ++wrong_by_decade[k + 14];
  }
  std::string decades() const {
    std::string out;
    for (int k = 0; k < 13; ++k)
      if (wrong_by_decade[k]) out += " 1e" + std::to_string(k - 14) + ":" + std::to_string(wrong_by_decade[k]);
    return out.empty() ? " none" : out;
  }
};

struct Study {
  Tally fcl, ccd, unscaled;
  double fcl_s = 0, ccd_s = 0, exact_s = 0;
};

Study run_study(const std::vector<Query>& queries, const V& offset) {
  Study st;
  for (const Query& q0 : queries) {
    const Query q{shifted(q0.s, offset), {q0.box.min + offset, q0.box.max + offset}};
    auto t0 = std::chrono::steady_clock::now();
    bool truth;
    const bool is_robust = robust(q.s, q.box, kSegmentBoxBand, &truth);
    st.exact_s += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const bool f = fcl_ref::segment_intersects_box(q.s, q.box);
    st.fcl_s += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const bool c = ccd_ref::segment_intersects_box(q.s, q.box);
    st.ccd_s += seconds_since(t0);
    st.fcl.add(f, truth, is_robust, q);
    st.ccd.add(c, truth, is_robust, q);
    st.unscaled.add(fcl_ref::segment_intersects_box_unscaled(q.s, q.box), truth, is_robust, q);
  }
  return st;
}

void print_tally(const char* who, const char* set, const V& offset, const Tally& t) {
  std::printf("[FclCcd] segment-box %-8s %-13s offset %5.0e m: robust %d, wrong %d | in band (1e-6 m) %d, wrong %d"
              " (%.1f%%; %d false hits, %d false misses) | wrong by flip distance:%s\n",
              who, set, offset.x(), t.robust, t.robust_wrong, t.band, t.band_wrong,
              t.band ? 100.0 * t.band_wrong / t.band : 0.0, t.false_hits, t.false_misses, t.decades().c_str());
}

}  // namespace

TEST(FclCcdReferees, SegmentBoxAnalyticCases) {
  const double h = 0.01;  // a 2 cm box at head height
  const Box3 box = cube_at(kHead, h);
  struct Case {
    const char* what;
    Segment3 s;
    bool expected;
  };
  const V x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const V edge = kHead + h * (x + y), diag = (x + y).normalized(), along = (x - y).normalized();
  const std::vector<Case> cases = {
      {"through the centre", {kHead - 2 * h * x, kHead + 2 * h * x}, true},
      {"beside the top face at 1 mm", {kHead + (h + kMm) * y - 2 * h * x, kHead + (h + kMm) * y + 2 * h * x}, false},
      {"1 mm inside the top face", {kHead + (h - kMm) * y - 2 * h * x, kHead + (h - kMm) * y + 2 * h * x}, true},
      {"one end inside", {kHead, kHead + V(0.05, 0.03, 0.02)}, true},
      {"wholly inside", {kHead - 0.5 * h * x, kHead + 0.5 * h * z}, true},
      {"short, 1 mm before the face", {kHead + (h + kMm) * x, kHead + (h + 3 * kMm) * x}, false},
      {"along +z through", {kHead - 2 * h * z, kHead + 2 * h * z}, true},
      {"along -z through", {kHead + 2 * h * z, kHead - 2 * h * z}, true},
      {"along -z, 1 mm beside", {kHead + (h + kMm) * x + 2 * h * z, kHead + (h + kMm) * x - 2 * h * z}, false},
      {"1 mm past an edge", {edge + kMm * diag - 2 * h * along, edge + kMm * diag + 2 * h * along}, false},
      {"1 mm into an edge", {edge - kMm * diag - 2 * h * along, edge - kMm * diag + 2 * h * along}, true},
      {"point inside", {kHead + V(0.003, -0.002, 0.001), kHead + V(0.003, -0.002, 0.001)}, true},
      {"point 1 mm outside", {kHead + (h + kMm) * z, kHead + (h + kMm) * z}, false},
  };
  for (const V& offset : {V(0, 0, 0), kFar}) {
    const Box3 b{box.min + offset, box.max + offset};
    for (const Case& c : cases) {
      const Segment3 s = shifted(c.s, offset);
      ASSERT_EQ(exact::segment_intersects_box(s, b), c.expected) << c.what;
      EXPECT_EQ(fcl_ref::segment_intersects_box(s, b), c.expected) << c.what << ", offset " << offset.x();
      EXPECT_EQ(ccd_ref::segment_intersects_box(s, b), c.expected) << c.what << ", offset " << offset.x();
    }
  }

  // Zero-extent boxes: a 2 cm square of height 0, and a point.
  const Box3 square{kHead - V(h, 0, h), kHead + V(h, 0, h)};
  const std::vector<Case> flat = {
      {"crossing the square", {kHead + V(0.002, -h, 0.003), kHead + V(0.002, h, 0.003)}, true},
      {"parallel, 1 mm above", {kHead + V(-2 * h, kMm, 0), kHead + V(2 * h, kMm, 0)}, false},
      {"crossing the plane 1 mm beside", {kHead + V(h + kMm, -h, 0), kHead + V(h + kMm, h, 0)}, false},
      {"oblique through", {kHead + V(-h, -h, -h), kHead + V(h, h, h)}, true},
  };
  for (const Case& c : flat) {
    ASSERT_EQ(exact::segment_intersects_box(c.s, square), c.expected) << c.what;
    EXPECT_EQ(fcl_ref::segment_intersects_box(c.s, square), c.expected) << "square: " << c.what;
    EXPECT_EQ(ccd_ref::segment_intersects_box(c.s, square), c.expected) << "square: " << c.what;
  }
  const Box3 point{kHead, kHead};
  const Segment3 miss{kHead + V(-h, kMm, 0), kHead + V(h, kMm, 0)};
  EXPECT_FALSE(fcl_ref::segment_intersects_box(miss, point));
  EXPECT_FALSE(ccd_ref::segment_intersects_box(miss, point));
  // Exactly touching cases are inside any band: printed, not asserted.
  const Segment3 through{kHead - h * x, kHead + h * x};                          // through the point box
  const Segment3 in_face{kHead + h * y - 2 * h * x, kHead + h * y + 2 * h * x};  // lying in the top face
  std::printf("[FclCcd] exactly touching (exact: true): segment through a point box fcl %d ccd %d;"
              " segment in a face plane fcl %d ccd %d; segment in the square's plane fcl %d ccd %d\n",
              fcl_ref::segment_intersects_box(through, point), ccd_ref::segment_intersects_box(through, point),
              fcl_ref::segment_intersects_box(in_face, box), ccd_ref::segment_intersects_box(in_face, box),
              fcl_ref::segment_intersects_box(through, square), ccd_ref::segment_intersects_box(through, square));

  EXPECT_THROW(fcl_ref::segment_intersects_box({V(NAN, 0, 0), V(0, 0, 0)}, box), Error);
  EXPECT_THROW(ccd_ref::segment_intersects_box({V(0, 0, 0), V(0, INFINITY, 0)}, box), Error);
  EXPECT_THROW(fcl_ref::segment_intersects_box({V(0, 0, 0), V(0, 0, 0)}, {box.max, box.min}), Error);
}

TEST(FclCcdReferees, SegmentBoxAgreesWithExactOutsideTheBand) {
  std::mt19937_64 rng(20240611);
  const std::vector<Query> uniform = uniform_queries(12000, rng);
  const std::vector<Query> near = near_touching_queries(3000, rng);
  for (const V& offset : {V(0, 0, 0), kFar}) {
    for (const auto& [name, set] : {std::pair{"uniform", &uniform}, std::pair{"near-touching", &near}}) {
      const Study st = run_study(*set, offset);
      print_tally("fcl", name, offset, st.fcl);
      print_tally("ccd", name, offset, st.ccd);
      print_tally("fcl-raw", name, offset, st.unscaled);  // no centring, no mm: printed only
      EXPECT_EQ(st.fcl.robust_wrong, 0) << name << " offset " << offset.x();
      EXPECT_EQ(st.ccd.robust_wrong, 0) << name << " offset " << offset.x();
      const double n = static_cast<double>(set->size());
      std::printf("[FclCcd] segment-box %s offset %.0e m: per query fcl %.2f us, ccd %.2f us, exact (2-3 calls) %.2f us\n",
                  name, offset.x(), 1e6 * st.fcl_s / n, 1e6 * st.ccd_s / n, 1e6 * st.exact_s / n);
    }
  }
}

// ---------------------------------------------------------------------------
// Segment-segment distance.

TEST(FclCcdReferees, SegmentDistanceAnalyticCases) {
  const V x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const V o = kHead;
  const Segment3 ax{o, o + 10 * kMm * x};
  auto near = [](const V& p, const V& q) { return (p - q).norm() < 1e-15; };

  // Parallel at 3 mm: the witnesses are not unique, but they must lie 3 mm apart, across.
  SegmentDistance d = fcl_ref::segment_distance(ax, {o + V(2, 3, 0) * kMm, o + V(8, 3, 0) * kMm});
  EXPECT_NEAR(d.distance, 3 * kMm, 1e-15);
  EXPECT_NEAR((d.pa - d.pb).norm(), 3 * kMm, 1e-15);
  EXPECT_NEAR(d.pa.y(), o.y(), 1e-15);
  EXPECT_TRUE(near(d.pa, ax.a + d.s * (ax.b - ax.a)));

  // Crossing at (5 mm, 0, 0).
  d = fcl_ref::segment_distance(ax, {o + V(5, -4, 0) * kMm, o + V(5, 4, 0) * kMm});
  EXPECT_NEAR(d.distance, 0, 1e-15);
  EXPECT_TRUE(near(d.pa, o + 5 * kMm * x) && near(d.pb, o + 5 * kMm * x));
  EXPECT_NEAR(d.s, 0.5, 1e-13);
  EXPECT_NEAR(d.t, 0.5, 1e-13);

  // Skew and perpendicular, 2 mm apart, the second along -z (the antiparallel rotation).
  d = fcl_ref::segment_distance(ax, {o + V(7, 2, 4) * kMm, o + V(7, 2, -4) * kMm});
  EXPECT_NEAR(d.distance, 2 * kMm, 1e-15);
  EXPECT_TRUE(near(d.pa, o + 7 * kMm * x) && near(d.pb, o + V(7, 2, 0) * kMm));
  EXPECT_NEAR(d.s, 0.7, 1e-13);
  EXPECT_NEAR(d.t, 0.5, 1e-13);

  // End to end, a 3-4-5 triangle: 5 mm from a.b to b.a.
  d = fcl_ref::segment_distance(ax, {o + V(13, 4, 0) * kMm, o + V(20, 10, 0) * kMm});
  EXPECT_NEAR(d.distance, 5 * kMm, 1e-15);
  EXPECT_DOUBLE_EQ(d.s, 1);
  EXPECT_DOUBLE_EQ(d.t, 0);

  // Both along z, antiparallel, 1 mm apart.
  d = fcl_ref::segment_distance({o, o + 10 * kMm * z}, {o + V(1, 0, 12) * kMm, o + V(1, 0, 3) * kMm});
  EXPECT_NEAR(d.distance, 1 * kMm, 1e-15);

  // Zero-length segments: a point 2 mm off the segment, on it, and point-point.
  const V p = o + V(5, 2, 0) * kMm;
  d = fcl_ref::segment_distance({p, p}, ax);
  EXPECT_NEAR(d.distance, 2 * kMm, 1e-15);
  EXPECT_NEAR(d.t, 0.5, 1e-13);
  EXPECT_TRUE(near(d.pb, o + 5 * kMm * x));
  const V on = o + 5 * kMm * x;
  d = fcl_ref::segment_distance(ax, {on, on});
  EXPECT_NEAR(d.distance, 0, 1e-15);
  EXPECT_TRUE(near(d.pa, on) && near(d.pb, on));
  EXPECT_NEAR(d.s, 0.5, 1e-13);
  d = fcl_ref::segment_distance({p, p}, {o, o});
  EXPECT_NEAR(d.distance, (p - o).norm(), 1e-15);
  // FCL's touching path (distance -1, no witnesses): a point exactly on a
  // segment along z, all coordinates dyadic so that the millimetre frame is
  // exact (the capsule's pose is the identity), and two equal points.
  const V mid(0.03125, 1.625, 0.0625);
  const Segment3 az{mid - std::ldexp(1.0, -8) * z, mid + std::ldexp(1.0, -8) * z};
  d = fcl_ref::segment_distance(az, {mid, mid});
  EXPECT_EQ(d.distance, 0);
  EXPECT_EQ(d.pa, mid);
  EXPECT_EQ(d.pb, mid);
  EXPECT_EQ(d.s, 0.5);
  d = fcl_ref::segment_distance({p, p}, {p, p});
  EXPECT_EQ(d.distance, 0);
  EXPECT_EQ(d.pa, p);

  EXPECT_THROW(fcl_ref::segment_distance(ax, {V(0, NAN, 0), V(0, 0, 0)}), Error);
}

TEST(FclCcdReferees, SegmentDistanceMatchesExact) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-0.025, 0.025), expo(-12, -4), unit(0, 1);
  // Bound: 1e-12 m. In the millimetre frame centred on the first segment the
  // subtractions are exact (Sterbenz) and FCL's closest-point routine rounds a
  // few times on 100 mm coordinates (~1e-14 mm); 1e-12 m leaves room for
  // ill-conditioned near-parallel pairs. The witnesses are converted back to
  // the original frame, which at 10 km rounds them to ~2e-12 m.
  for (const V& offset : {V(0, 0, 0), kFar}) {
    double max_err = 0, max_off_segment = 0, fcl_s = 0;
    int n = 0;
    for (int i = 0; i < 4000; ++i) {
      Segment3 a{kHead + V(u(rng), u(rng), u(rng)), kHead + V(u(rng), u(rng), u(rng))};
      Segment3 b{kHead + V(u(rng), u(rng), u(rng)), kHead + V(u(rng), u(rng), u(rng))};
      if (i % 4 == 1) {  // passing within 10^U(-12,-4) m of a point of a
        const V q = a.a + unit(rng) * (a.b - a.a);
        const V dir = (a.b - a.a).cross(V(u(rng), u(rng), u(rng))).normalized();
        const V side = dir.cross(a.b - a.a).normalized();
        const V c = q + std::pow(10.0, expo(rng)) * side;
        b = {c - 0.01 * unit(rng) * dir, c + 0.01 * unit(rng) * dir};
      } else if (i % 4 == 2) {  // nearly parallel
        b = {a.a + V(u(rng), u(rng), u(rng)) * 0.1, a.b + V(u(rng), u(rng), u(rng)) * 0.1};
      } else if (i % 16 == 3) {
        b.b = b.a;
      }
      a = shifted(a, offset), b = shifted(b, offset);
      const auto t0 = std::chrono::steady_clock::now();
      const SegmentDistance d = fcl_ref::segment_distance(a, b);
      fcl_s += seconds_since(t0);
      // The referee sees the query shifted back by -offset: an exact
      // subtraction (Sterbenz: every coordinate is within a factor 2 of the
      // offset's), so the same geometry. Needed because
      // exact::segment_squared_distance converts with CGAL::to_double, which
      // returns the lazy number's interval approximation when it is within 1e-5
      // relative: at 10 km that interval is ~1e-12 m wide.
      const Segment3 la = shifted(a, -offset), lb = shifted(b, -offset);
      const double truth = std::sqrt(exact::segment_squared_distance(la, lb));
      max_err = std::max(max_err, std::abs(d.distance - truth));
      const V pa = d.pa - offset, pb = d.pb - offset;
      max_off_segment = std::max({max_off_segment, std::sqrt(exact::segment_squared_distance({pa, pa}, la)),
                                  std::sqrt(exact::segment_squared_distance({pb, pb}, lb))});
      ++n;
    }
    std::printf("[FclCcd] segment distance offset %.0e m: %d pairs, max |fcl - exact| %.3g m, witnesses off"
                " their segments by at most %.3g m (fcl %.2f us per pair)\n",
                offset.x(), n, max_err, max_off_segment, 1e6 * fcl_s / n);
    EXPECT_LT(max_err, 1e-12) << "offset " << offset.x();
    EXPECT_LT(max_off_segment, offset.x() == 0 ? 1e-15 : 1e-11) << "offset " << offset.x();
  }
}

// ---------------------------------------------------------------------------
// Point against the scalp.

namespace {

// Shell of face f: the exact predicate, skipped when p is outside the face's
// box grown by the shell plus 1 um (every shell point is within
// max(thickness, tolerance) of the triangle, so the skip never changes the answer).
bool exact_union(const TriMesh& m, const V& p, const ShellParams& shell) {
  const double grow = std::max(shell.thickness_m, shell.tolerance_m) + 1e-6;
  for (const auto& f : m.faces) {
    const V &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    if ((p.array() < a.cwiseMin(b).cwiseMin(c).array() - grow).any() ||
        (p.array() > a.cwiseMax(b).cwiseMax(c).array() + grow).any())
      continue;
    if (exact::point_in_triangle_shell(p, a, b, c, shell)) return true;
  }
  return false;
}

TriMesh flat_patch(const V& centre, double half) {
  TriMesh m;
  m.vertices = {centre + V(-half, 0, -half), centre + V(-half, 0, half), centre + V(half, 0, half),
                centre + V(half, 0, -half)};
  m.faces = {{0, 1, 2}, {0, 2, 3}};  // counter-clockwise seen from +y
  return m;
}

// A coarse spherical cap (radius 9 cm, +-31 degrees around +y, n x n quads
// split along a diagonal): curved, with creases of about 10 degrees.
TriMesh sphere_cap(const V& centre, int n) {
  TriMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = -1 + 2.0 * i / n, v = -1 + 2.0 * j / n;
      m.vertices.push_back(centre + 0.09 * V(0.6 * u, 1, 0.6 * v).normalized());
    }
  auto id = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.faces.emplace_back(id(i, j), id(i, j + 1), id(i + 1, j + 1));
      m.faces.emplace_back(id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
  return m;
}

// A wavy height field over 6 cm (amplitude 4 mm, wavelength 4 cm, n x n
// quads): convex and concave creases and saddles.
TriMesh wavy_patch(const V& centre, int n) {
  TriMesh m;
  const double k = 2 * std::numbers::pi / 0.04;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = -0.03 + 0.06 * i / n, z = -0.03 + 0.06 * j / n;
      m.vertices.push_back(centre + V(x, 0.004 * std::sin(k * x) * std::cos(k * z), z));
    }
  auto id = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.faces.emplace_back(id(i, j), id(i, j + 1), id(i + 1, j + 1));
      m.faces.emplace_back(id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
  return m;
}

// Largest angle between the normals of two faces sharing a vertex.
double max_crease(const TriMesh& m) {
  std::vector<V> n;
  for (const auto& f : m.faces)
    n.push_back((m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).normalized());
  double worst = 0;
  for (size_t f = 0; f < m.faces.size(); ++f)
    for (size_t g = f + 1; g < m.faces.size(); ++g) {
      bool shared = false;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) shared |= m.faces[f][i] == m.faces[g][j];
      if (shared) worst = std::max(worst, std::acos(std::clamp(n[f].dot(n[g]), -1.0, 1.0)));
    }
  return worst;
}

}  // namespace

TEST(FclCcdReferees, FclScalpAnalyticCases) {
  const V c = kHead;
  const TriMesh patch = flat_patch(c, 0.02);
  const ShellParams behind{0.002, 0.0}, both{0.002, 0.002};
  const fcl_ref::FclScalp scalp(patch, behind), scalp_front(patch, both);
  const V up(0, 1, 0), q = c + V(0.005, 0, 0.003);  // q is on face 1 (below the diagonal z = x)

  EXPECT_FALSE(scalp.query(q + kMm * up).hit) << "1 mm in front, tolerance 0";
  const PointHit front = scalp_front.query(q + kMm * up);
  EXPECT_TRUE(front.hit) << "1 mm in front, tolerance 2 mm";
  EXPECT_EQ(front.face, 1);
  EXPECT_NEAR(front.depth, -kMm, 1e-15);

  const PointHit below = scalp.query(q - kMm * up);
  ASSERT_TRUE(below.hit) << "1 mm behind, thickness 2 mm";
  EXPECT_EQ(below.face, 1);
  EXPECT_NEAR(below.depth, kMm, 1e-15);
  EXPECT_LT((below.closest - q).norm(), 1e-15);
  EXPECT_LT((below.normal - up).norm(), 1e-15);

  EXPECT_FALSE(scalp.query(q - 3 * kMm * up).hit) << "3 mm behind";
  const PointHit on = scalp.query(q);  // FCL's distance fails on the surface: the touch probe answers
  EXPECT_TRUE(on.hit) << "on the surface";
  EXPECT_EQ(on.face, 1);
  EXPECT_EQ(on.depth, 0);
  const V diagonal = c + V(0.004, 0, 0.004);
  EXPECT_TRUE(scalp.query(diagonal).hit) << "on the shared edge";
  EXPECT_TRUE(scalp.query(patch.vertices[0]).hit) << "on a corner";
  EXPECT_FALSE(scalp.query(c + V(0.025, -0.001, 0)).hit) << "beside the patch";
  EXPECT_FALSE(scalp.query(c + V(0.0201, -0.001, 0)).hit) << "0.1 mm beside the patch";

  EXPECT_THROW(scalp.query(V(NAN, 0, 0)), Error);
  EXPECT_THROW(fcl_ref::FclScalp(TriMesh{}, behind), Error);
}

TEST(FclCcdReferees, FclScalpAgreesWithExactShellsAwayFromEdges) {
  const ShellParams shell{0.002, 0.0005};
  const double max_offset = 0.003;  // points from 3 mm behind to 1 mm in front of their face
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1), offset(-max_offset, 0.001);
  for (const char* mesh_name : {"sphere cap", "wavy patch"})
    for (const V& shift : {V(0, 0, 0), kFar}) {
      const V centre = V(0, 1.55, 0) + shift;
      const TriMesh mesh = std::string(mesh_name) == "sphere cap" ? sphere_cap(centre, 6) : wavy_patch(centre, 8);
      // Away from edges: the point's projection is at least `margin` inside
      // the face it was made from. Across a crease of angle theta the
      // neighbour is nearer only within |s| tan(theta/2) of the edge, so with
      // this margin the face is the nearest one and "nearest face only" must
      // agree with the exact union of shells.
      const double theta = max_crease(mesh);
      const double margin = max_offset * std::tan(theta / 2) + 1e-4;
      const fcl_ref::FclScalp scalp(mesh, shell);
      std::uniform_int_distribution<int> face(0, static_cast<int>(mesh.faces.size()) - 1);
      int interior = 0, interior_wrong = 0, edge = 0, edge_fcl_only = 0, edge_exact_only = 0, hits = 0;
      double query_s = 0;
      for (int i = 0; i < 3000; ++i) {
        const int f = face(rng);
        const V &a = mesh.vertices[mesh.faces[f][0]], &b = mesh.vertices[mesh.faces[f][1]],
                &c = mesh.vertices[mesh.faces[f][2]];
        double s = unit(rng), t = unit(rng);
        if (s + t > 1) s = 1 - s, t = 1 - t;
        const V q = a + s * (b - a) + t * (c - a);
        const V n = (b - a).cross(c - a).normalized();
        const double h = offset(rng);
        const V p = q + h * n;
        double m = 1e300;  // distance from q to the face's edges
        for (const auto& [e0, e1] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
          m = std::min(m, (q - e0).cross(e1 - e0).norm() / (e1 - e0).norm());

        const auto t0 = std::chrono::steady_clock::now();
        const PointHit got = scalp.query(p);
        query_s += seconds_since(t0);
        const bool truth = exact_union(mesh, p, shell);
        hits += truth;
        if (m >= margin) {
          ++interior;
          interior_wrong += got.hit != truth;
          EXPECT_EQ(got.hit, truth) << mesh_name << ", interior point, face " << f << ", offset " << h;
          if (got.hit) {
            EXPECT_EQ(got.face, f);
            EXPECT_NEAR(got.depth, -h, 1e-11);  // 1e-11: p and q are rounded to ~2e-12 m at 10 km
            EXPECT_LT((got.closest - q).norm(), 1e-11);
            EXPECT_LT((got.normal - n).norm(), 1e-12);
          }
        } else {
          ++edge;
          edge_fcl_only += got.hit && !truth;
          edge_exact_only += !got.hit && truth;
        }
      }
      std::printf("[FclCcd] FclScalp vs exact shell union, %s (creases <= %.1f deg), offset %.0e m: %d points"
                  " (%d exact hits); interior (margin %.2f mm) %d, wrong %d; near an edge %d: fcl hit/exact miss %d,"
                  " fcl miss/exact hit %d (%.1f%%); %.2f us per query\n",
                  mesh_name, theta * 180 / std::numbers::pi, shift.x(), interior + edge, hits, margin * 1e3, interior,
                  interior_wrong, edge, edge_fcl_only, edge_exact_only,
                  edge ? 100.0 * (edge_fcl_only + edge_exact_only) / edge : 0.0, 1e6 * query_s / (interior + edge));
      EXPECT_GT(interior, 300);  // the wavy patch's 7.5 mm cells leave ~13% of points interior
      EXPECT_GT(hits, 1000);
    }
}

// ---------------------------------------------------------------------------
// Hair-hair close pairs.

namespace {

std::vector<ClosePair> brute_force(const StrandSet& set, double tol) {
  std::vector<ClosePair> out;
  const int n = static_cast<int>(set.positions.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (i / set.masses_per_strand != j / set.masses_per_strand &&
          (set.positions[i] - set.positions[j]).squaredNorm() <= tol * tol)
        out.push_back({i, j});
  return out;
}

StrandSet random_strands(int strands, int masses, double box, const V& origin, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, box);
  StrandSet set;
  set.masses_per_strand = masses;
  for (int i = 0; i < strands * masses; ++i) set.positions.push_back(origin + V(u(rng), u(rng), u(rng)));
  return set;
}

}  // namespace

TEST(FclCcdReferees, ClosePairsEqualsBruteForce) {
  std::mt19937_64 rng(3);
  for (const V& offset : {V(0, 0, 0), kFar}) {
    for (const auto& [strands, masses] : {std::pair{20, 10}, std::pair{100, 20}}) {
      const StrandSet set = random_strands(strands, masses, 0.05, kHead + offset, rng);
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<ClosePair> got = fcl_ref::close_pairs(set, 0.003);
      const double fcl_s = seconds_since(t0);
      const std::vector<ClosePair> want = brute_force(set, 0.003);
      EXPECT_EQ(got, want) << strands << " x " << masses << ", offset " << offset.x();
      EXPECT_GT(want.size(), 0u);
      std::printf("[FclCcd] close_pairs %d x %d in 5 cm, tol 3 mm, offset %.0e m: %zu pairs (brute force %zu),"
                  " fcl %.2f ms\n",
                  strands, masses, offset.x(), got.size(), want.size(), 1e3 * fcl_s);
    }
  }

  // Pairs exactly at the tolerance count (touching): a power-of-two tolerance
  // and positions on a 2^-10 m grid make every difference exact.
  const double tol = std::ldexp(1.0, -8);
  StrandSet grid;
  grid.masses_per_strand = 2;
  grid.positions = {V(0, 0, 0), V(1, 1, 1), V(tol, 0, 0), V(1, 1, 1 + tol + std::ldexp(1.0, -10))};
  const std::vector<ClosePair> exact_pairs = {{0, 2}};
  EXPECT_EQ(fcl_ref::close_pairs(grid, tol), exact_pairs);
  EXPECT_EQ(brute_force(grid, tol), exact_pairs);

  StrandSet ragged;
  ragged.masses_per_strand = 3;
  ragged.positions = {V(0, 0, 0), V(1, 0, 0)};
  EXPECT_THROW(fcl_ref::close_pairs(ragged, 0.003), Error);
  EXPECT_THROW(fcl_ref::close_pairs(grid, NAN), Error);
}
