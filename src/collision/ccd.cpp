#include "collision/ccd.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace hairlod {
namespace {

using Vec3 = Eigen::Vector3d;

// A box of parameters: t in [t0, t1], u in [u0, u1], v in [v0, v1]; splits: since [0, 1]^3.
struct Box {
  double t0, t1, u0, u1, v0, v1;
  int splits = 0;
};
constexpr int kExactEverySplits = 24;
constexpr int kKrawczykEverySplits = 4;  // measured: more often costs more than it saves on tangent contacts

// A min-heap on t0; of boxes with the same t0 the most split first (depth first there: a contact
// is reached down one path instead of across every box at that time). The order changes neither
// the answer nor the time of impact (every box at the least t0 is done before any later one),
// only how many boxes a contact takes (measured: 15.4 to 12.6 a query on erleben-spikes edge-edge).
struct LaterFirst {
  bool operator()(const Box& a, const Box& b) const { return a.t0 > b.t0 || (a.t0 == b.t0 && a.splits < b.splits); }
};

// Exact arithmetic on doubles (Shewchuk 1997, "Adaptive precision floating-point arithmetic"): a
// value as a sum of non-overlapping doubles, smallest first; its sign is its largest component's.
struct Expansion {
  std::array<double, 96> e;  // up to 6 x 3 products of 4 components, and the offset
  int n = 0;
  // += b (Grow-Expansion with zero elimination).
  void add(double b) {
    double q = b;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const double x = q + e[size_t(i)], bv = x - q, y = (q - (x - bv)) + (e[size_t(i)] - bv);  // Two-Sum
      q = x;
      if (y != 0) e[size_t(m++)] = y;
    }
    if (q != 0) e[size_t(m++)] = q;
    n = m;
  }
  // += a * b * c exactly: a * b as two doubles (fma), each times c as two.
  void add_product(double a, double b, double c) {
    const double ab = a * b, ab_err = std::fma(a, b, -ab);
    for (const double x : {ab, ab_err}) {
      const double xc = x * c;
      add(std::fma(x, c, -xc));
      add(xc);
    }
  }
  int sign() const { return n == 0 ? 0 : e[size_t(n - 1)] > 0 ? 1 : -1; }
};

// The four moving points of a query and how F combines them at (t, u, v).
struct Primitives {
  std::array<MovingPoint, 4> m;
  bool vertex_face = true;
  // F = a + u b + v c at one time, from the four points then:
  //   vertex-face  a = x0 - x1, b = x1 - x2, c = x1 - x3;  edge-edge  a = x0 - x2, b = x1 - x0, c = x2 - x3.
  struct Affine {
    Vec3 a, b, c;
  };
  Affine at_time(double t) const {
    std::array<Vec3, 4> x;
    for (size_t i = 0; i < 4; ++i) x[i] = m[i].t0 + t * (m[i].t1 - m[i].t0);
    if (vertex_face) return {x[0] - x[1], x[1] - x[2], x[1] - x[3]};
    return {x[0] - x[2], x[1] - x[0], x[2] - x[3]};
  }
  // sign(F_k(t, u, v) - offset), exactly. F is a sum of terms w x(t), w one of +-1, +-u, +-v (each
  // exact: no 1 - u - v is formed) and x(t) = x0 - t x0 + t x1, so every product is of three doubles.
  int exact_sign(int k, double t, double u, double v, double offset) const {
    struct Term {
      int point;
      double w;
    };
    const std::array<Term, 6> vf = {{{0, 1}, {1, -1}, {1, u}, {1, v}, {2, -u}, {3, -v}}};
    const std::array<Term, 6> ee = {{{0, 1}, {0, -u}, {1, u}, {2, -1}, {2, v}, {3, -v}}};
    // The 18 products a b c, each of three doubles (the offset comes on top).
    std::array<std::array<double, 3>, 18> products;
    size_t n = 0;
    for (const Term& term : vertex_face ? vf : ee) {
      const MovingPoint& m_i = m[size_t(term.point)];
      products[n++] = {1, term.w, m_i.t0[k]};
      products[n++] = {-t, term.w, m_i.t0[k]};
      products[n++] = {t, term.w, m_i.t1[k]};
    }
    // A filter first: the terms summed in doubles. Each product rounds twice and the sum 18 times,
    // each by at most 2^-53 of what it rounds (and 2^-1074 in the subnormals), so the error stays
    // under 24 x 2^-53 of the terms' absolute sum; beyond twice that the sign is known.
    double sum = -offset, magnitude = std::abs(offset);
    for (const auto& [a, b, c] : products) {
      const double x = a * b * c;
      sum += x, magnitude += std::abs(x);
    }
    const double bound = 48 * 0x1p-53 * magnitude + 64 * std::numeric_limits<double>::denorm_min();
    if (sum > bound) return 1;
    if (sum < -bound) return -1;
    Expansion x;
    x.add(-offset);
    for (const auto& [a, b, c] : products)
      if (b != 0) x.add_product(a, b, c);
    return x.sign();
  }
  // Two of the points are one primitive, two (or one) the other: their swept boxes.
  void swept_boxes(Vec3& lo_a, Vec3& hi_a, Vec3& lo_b, Vec3& hi_b) const {
    const int first_b = vertex_face ? 1 : 2;
    lo_a = hi_a = m[0].t0, lo_b = hi_b = m[size_t(first_b)].t0;
    for (int i = 0; i < 4; ++i)
      for (const Vec3& x : {m[size_t(i)].t0, m[size_t(i)].t1}) {
        Vec3& lo = i < first_b ? lo_a : lo_b;
        Vec3& hi = i < first_b ? hi_a : hi_b;
        lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      }
  }
};

// The coplanarity cubic, the filter on time. A gap of 0 needs the four points coplanar:
// det(t) = e1 . (e2 x e3) = 0, e_i = x_i(t) - x_0(t); a gap within a separation d needs
// |det(t)| <= d |e_a(t)| |e_b(t)| (e_a, e_b the triangle's two edges from a, or the two edges:
// |det| is their cross product's length times the distance of p from the plane, or of the two
// lines). det is a cubic in t; its Bernstein coefficients over [0, 1] are means of determinants
// of the corner differences, computed with a bound on their rounding (32 eps of the permanent:
// the differences round by at most eps each, Shewchuk's orient3d bound is 7 eps, the means 2).
// The times where det may vanish within that bound (plus d L_a L_b, each length at most its
// larger end value) are kept; de Casteljau halves a piece while some coefficient is beyond the
// band, down to 2^-max_depth, each halving adding 4 eps of the largest coefficient to the bound.
double det3(const Vec3& a, const Vec3& b, const Vec3& c) { return a.dot(b.cross(c)); }
double permanent3(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 x = a.cwiseAbs(), y = b.cwiseAbs(), z = c.cwiseAbs();
  return x[0] * (y[1] * z[2] + y[2] * z[1]) + x[1] * (y[0] * z[2] + y[2] * z[0]) + x[2] * (y[0] * z[1] + y[1] * z[0]);
}

// The intervals of [0, 1] where the primitives may come within `separation`, in time order.
// At most kMaxTimes intervals; past that the last one reaches to t = 1 (kept, so conservative).
constexpr size_t kMaxTimes = 16;
struct Times {
  std::array<std::pair<double, double>, kMaxTimes> at;
  size_t n = 0;
  void add(double t0, double t1) {
    if (n > 0 && at[n - 1].second == t0) at[n - 1].second = t1;
    else if (n == kMaxTimes) at[n - 1].second = 1;
    else at[n++] = {t0, t1};
  }
};

Times coplanar_times(const Primitives& q, double separation) {
  constexpr double eps = 0x1p-53;
  constexpr int max_depth = 20;
  std::array<std::array<Vec3, 2>, 3> d;  // d[i][s]: x_{i+1} - x_0 at t = s
  for (size_t i = 0; i < 3; ++i)
    d[i] = {q.m[i + 1].t0 - q.m[0].t0, q.m[i + 1].t1 - q.m[0].t1};
  std::array<double, 4> bernstein{};
  double permanent_max = 0;
  std::array<double, 4> permanent{};
  for (unsigned mask = 0; mask < 8; ++mask) {  // bit i: factor i at t = 1; coefficient k: k factors at 1
    const size_t k = size_t(__builtin_popcount(mask));
    const Vec3 &x = d[0][mask & 1], &y = d[1][(mask >> 1) & 1], &z = d[2][(mask >> 2) & 1];
    bernstein[k] += det3(x, y, z), permanent[k] += permanent3(x, y, z);
  }
  for (size_t k = 1; k < 3; ++k) bernstein[k] /= 3, permanent[k] /= 3;
  for (const double x : permanent) permanent_max = std::max(permanent_max, x);
  double band = 32 * eps * permanent_max;
  if (separation > 0) {
    const auto longest = [](const MovingPoint& from, const MovingPoint& to) {
      return std::max((to.t0 - from.t0).norm(), (to.t1 - from.t1).norm());
    };
    const double la = q.vertex_face ? longest(q.m[1], q.m[2]) : longest(q.m[0], q.m[1]);
    const double lb = q.vertex_face ? longest(q.m[1], q.m[3]) : longest(q.m[2], q.m[3]);
    band += separation * la * lb * (1 + 1e-12);
  }
  double largest = 0;
  for (const double x : bernstein) largest = std::max(largest, std::abs(x));
  struct Piece {
    double t0, t1;
    std::array<double, 4> b;
    int depth;
  };
  Times times;
  std::array<Piece, 2 * max_depth + 2> stack;  // depth first: at most one waiting half a level, and one more
  size_t pieces = 0;
  stack[pieces++] = {0, 1, bernstein, 0};
  while (pieces > 0) {
    const Piece c = stack[--pieces];
    const double slack = band * (1 + 1e-12) + 4 * eps * c.depth * largest;
    const auto [lo, hi] = std::minmax_element(c.b.begin(), c.b.end());
    if (*lo > slack || *hi < -slack) continue;  // det keeps one sign here: no contact
    if (c.depth == max_depth || (*lo >= -slack && *hi <= slack)) {  // no half of it could be dropped
      times.add(c.t0, c.t1);
      continue;
    }
    const auto& x = c.b;
    const double m01 = 0.5 * (x[0] + x[1]), m12 = 0.5 * (x[1] + x[2]), m23 = 0.5 * (x[2] + x[3]);
    const double m012 = 0.5 * (m01 + m12), m123 = 0.5 * (m12 + m23), mid = 0.5 * (m012 + m123);
    const double tm = 0.5 * (c.t0 + c.t1);
    stack[pieces++] = {tm, c.t1, {mid, m123, m23, x[3]}, c.depth + 1};
    stack[pieces++] = {c.t0, tm, {x[0], m01, m012, mid}, c.depth + 1};  // the earlier half first
  }
  return times;
}

// Krawczyk's test on a box from its corner values f (corner c: bit 0 t, bit 1 u, bit 2 v). F is
// multilinear, so in the box's own coordinates x in [0, 1]^3 it is the trilinear blend of f, and each
// column of its Jacobian ranges over the hull of the four corner differences along that axis. With
// Y the inverse Jacobian at the centre m, K = m - Y F(m) + (I - Y J_box) ([0, 1]^3 - m) inside the
// box (by a margin of 1/64 of it, far beyond the doubles' rounding) proves a zero of F in it
// (Krawczyk 1969; Moore, Kearfott and Cloud, "Introduction to Interval Analysis", 8.2).
bool krawczyk_zero(const std::array<Vec3, 8>& f) {
  Eigen::Matrix3d mid, rad;
  for (int d = 0; d < 3; ++d) {
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = -lo;
    for (int c = 0; c < 8; ++c)
      if (!(c & (1 << d))) {
        const Vec3 diff = f[size_t(c | (1 << d))] - f[size_t(c)];
        lo = lo.cwiseMin(diff), hi = hi.cwiseMax(diff);
      }
    mid.col(d) = 0.5 * (lo + hi), rad.col(d) = 0.5 * (hi - lo);
  }
  Vec3 centre = Vec3::Zero();
  for (const Vec3& x : f) centre += 0.125 * x;
  Eigen::Matrix3d jm;  // the Jacobian at the centre: the mean of each axis's four differences
  for (int d = 0; d < 3; ++d) {
    Vec3 sum = Vec3::Zero();
    for (int c = 0; c < 8; ++c)
      if (!(c & (1 << d))) sum += f[size_t(c | (1 << d))] - f[size_t(c)];
    jm.col(d) = 0.25 * sum;
  }
  bool invertible = false;
  double det = 0;
  Eigen::Matrix3d y;
  jm.computeInverseAndDetWithCheck(y, det, invertible, 0.0);
  // Well conditioned only (|det| at least 1e-8 of the columns' lengths' product), so that the
  // doubles' rounding (about 1e-16 times the condition) stays far inside the margin.
  const double scale = jm.col(0).norm() * jm.col(1).norm() * jm.col(2).norm();
  if (!invertible || !(std::abs(det) >= 1e-8 * scale) || !y.allFinite()) return false;
  const Eigen::Matrix3d c = Eigen::Matrix3d::Identity() - y * mid;
  const Eigen::Matrix3d r = y.cwiseAbs() * rad;
  const Vec3 newton = Vec3::Constant(0.5) - y * centre;
  const Vec3 reach = 0.5 * (c.cwiseAbs() + r).rowwise().sum();
  constexpr double margin = 1.0 / 64;
  return ((newton - reach).array() > margin).all() && ((newton + reach).array() < 1 - margin).all();
}

CcdResult solve(const Primitives& q, const CcdParams& p) {
  CcdResult r;
  // The rounding bound per axis: 128 ulps of the largest coordinate on it.
  Vec3 largest = Vec3::Zero();
  for (const MovingPoint& m : q.m) largest = largest.cwiseMax(m.t0.cwiseAbs()).cwiseMax(m.t1.cwiseAbs());
  const Vec3 rounding = 128 * std::ldexp(1.0, -52) * largest, reach = Vec3::Constant(p.separation_m) + rounding;
  const Vec3 near = reach + Vec3::Constant(p.tolerance_m);  // a corner this near zero accepts its box
  Vec3 lo_a, hi_a, lo_b, hi_b;
  q.swept_boxes(lo_a, hi_a, lo_b, hi_b);
  for (int k = 0; k < 3; ++k)
    if (lo_a[k] > hi_b[k] + reach[k] || lo_b[k] > hi_a[k] + reach[k]) return r;

  // A min-heap on t0, in a buffer kept per thread (no allocation per query once grown).
  thread_local std::vector<Box> heap;
  heap.clear();
  const auto push = [](const Box& b) { heap.push_back(b), std::push_heap(heap.begin(), heap.end(), LaterFirst{}); };
  const Times times = coplanar_times(q, p.separation_m);
  for (size_t k = 0; k < times.n; ++k) push({times.at[k].first, times.at[k].second, 0, 1, 0, 1});
  std::array<Vec3, 8> f;
  std::array<Primitives::Affine, 2> g;
  std::array<double, 2> cached_t = {-1, -1};  // no box has these times
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), LaterFirst{});
    const Box b = heap.back();
    heap.pop_back();
    if (q.vertex_face && b.u0 + b.v0 > 1) continue;  // outside the triangle
    if (++r.boxes > p.max_boxes) {
      r.contact = r.capped = true, r.toi_s = b.t0;
      return r;
    }
    // Corner c: bit 0 the time, bit 1 u, bit 2 v.
    // The gap's affine form at the box's two times, reused from the last box where they match (a
    // box split in u or v keeps its times).
    if (b.t0 != cached_t[0]) cached_t[0] = b.t0, g[0] = q.at_time(b.t0);
    if (b.t1 != cached_t[1]) cached_t[1] = b.t1, g[1] = q.at_time(b.t1);
    for (int c = 0; c < 8; ++c) {
      const Primitives::Affine& h = g[size_t(c & 1)];
      f[size_t(c)] = h.a + (c & 2 ? b.u1 : b.u0) * h.b + (c & 4 ? b.v1 : b.v0) * h.c;
    }
    Vec3 lo = f[0], hi = f[0];
    for (const Vec3& y : f) lo = lo.cwiseMin(y), hi = hi.cwiseMax(y);
    if ((lo.array() > reach.array()).any() || (hi.array() < -reach.array()).any()) continue;
    // Where only the rounding bound kept the box (a side of axis k within it of the separation), its
    // corners decide exactly: all beyond the separation on that side drops it. That costs about a
    // microsecond a corner, so it runs on a box about to be accepted and every few splits.
    const auto beyond_exactly = [&](int k, double side) {
      if ((side > 0 ? lo[k] : -hi[k]) <= p.separation_m - rounding[k]) return false;
      for (int c = 0; c < 8; ++c)
        if (side * q.exact_sign(k, c & 1 ? b.t1 : b.t0, c & 2 ? b.u1 : b.u0, c & 4 ? b.v1 : b.v0,
                                side * p.separation_m) <= 0)
          return false;
      return true;
    };
    // Accepted when its image is tolerance-small, or when one of its corners (inside the triangle)
    // lies within the tolerance and the separation's reach of zero on every axis: that point is as
    // near as a small box's corners, so the stated bound on false positives holds, and a tangent
    // contact is accepted without first being cut down to a tolerance-sized box (102 boxes on each
    // true contact of erleben-wedges vertex-face, 1 now).
    bool within_tolerance = ((hi - lo).array() < p.tolerance_m).all();
    for (int c = 0; c < 8 && !within_tolerance; c += 2)  // the corners at t0, the time reported
      within_tolerance = (f[size_t(c)].cwiseAbs().array() <= near.array()).all() &&
                         (!q.vertex_face || (c & 2 ? b.u1 : b.u0) + (c & 4 ? b.v1 : b.v0) <= 1);
    bool excluded = false;
    if (p.exact_corners && (within_tolerance || b.splits % kExactEverySplits == 0))
      for (int k = 0; k < 3 && !excluded; ++k) excluded = beyond_exactly(k, 1) || beyond_exactly(k, -1);
    if (excluded) continue;
    // Or when a zero is proven in it (inside the triangle; tried every few splits).
    const bool proven = !within_tolerance && b.splits % kKrawczykEverySplits == 0 && (lo.array() <= 0).all() &&
                        (hi.array() >= 0).all() && (!q.vertex_face || b.u1 + b.v1 <= 1) && krawczyk_zero(f);
    if (within_tolerance || proven) {
      r.contact = true, r.toi_s = b.t0;
      return r;
    }
    // Split the parameter that moves the corner values most.
    std::array<double, 3> spread = {0, 0, 0};
    for (int c = 0; c < 8; ++c)
      for (int d = 0; d < 3; ++d)
        if (!(c & (1 << d))) {
          const double s = (f[size_t(c | (1 << d))] - f[size_t(c)]).cwiseAbs().maxCoeff();
          spread[size_t(d)] = std::max(spread[size_t(d)], s);
        }
    const int d = int(std::max_element(spread.begin(), spread.end()) - spread.begin());
    Box lower = b, upper = b;
    lower.splits = upper.splits = b.splits + 1;
    if (d == 0) lower.t1 = upper.t0 = 0.5 * (b.t0 + b.t1);
    else if (d == 1) lower.u1 = upper.u0 = 0.5 * (b.u0 + b.u1);
    else lower.v1 = upper.v0 = 0.5 * (b.v0 + b.v1);
    push(lower), push(upper);
  }
  return r;
}

}  // namespace

CcdResult vertex_face_ccd(const VertexFaceQuery& q, const CcdParams& p) {
  return solve({{q.p, q.a, q.b, q.c}, true}, p);
}

CcdResult edge_edge_ccd(const EdgeEdgeQuery& q, const CcdParams& p) {
  return solve({{q.a0, q.a1, q.b0, q.b1}, false}, p);
}

}  // namespace hairlod
