#include "collision/ccd.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <vector>

namespace hairlod {
namespace {

using Vec3 = Eigen::Vector3d;

// A box of parameters: t in [t0, t1], u in [u0, u1], v in [v0, v1].
struct Box {
  double t0, t1, u0, u1, v0, v1;
};
struct LaterFirst {
  bool operator()(const Box& a, const Box& b) const { return a.t0 > b.t0; }  // a min-heap on t0
};

Vec3 at(const MovingPoint& m, double t) { return m.t0 + t * (m.t1 - m.t0); }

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
  // F at u, v for the four points at one time.
  Vec3 gap(const std::array<Vec3, 4>& x, double u, double v) const {
    if (vertex_face) return x[0] - x[1] - u * (x[2] - x[1]) - v * (x[3] - x[1]);
    return x[0] + u * (x[1] - x[0]) - x[2] - v * (x[3] - x[2]);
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
    Expansion x;
    x.add(-offset);
    for (const Term& term : vertex_face ? vf : ee) {
      if (term.w == 0) continue;
      const MovingPoint& m_i = m[size_t(term.point)];
      x.add_product(1, term.w, m_i.t0[k]);
      x.add_product(-t, term.w, m_i.t0[k]);
      x.add_product(t, term.w, m_i.t1[k]);
    }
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

CcdResult solve(const Primitives& q, const CcdParams& p) {
  CcdResult r;
  // The rounding bound per axis: 128 ulps of the largest coordinate on it.
  Vec3 largest = Vec3::Zero();
  for (const MovingPoint& m : q.m) largest = largest.cwiseMax(m.t0.cwiseAbs()).cwiseMax(m.t1.cwiseAbs());
  const Vec3 rounding = 128 * std::ldexp(1.0, -52) * largest, reach = Vec3::Constant(p.separation_m) + rounding;
  Vec3 lo_a, hi_a, lo_b, hi_b;
  q.swept_boxes(lo_a, hi_a, lo_b, hi_b);
  for (int k = 0; k < 3; ++k)
    if (lo_a[k] > hi_b[k] + reach[k] || lo_b[k] > hi_a[k] + reach[k]) return r;

  std::priority_queue<Box, std::vector<Box>, LaterFirst> boxes;
  boxes.push({0, 1, 0, 1, 0, 1});
  std::array<Vec3, 4> x0, x1;
  std::array<Vec3, 8> f;
  while (!boxes.empty()) {
    const Box b = boxes.top();
    boxes.pop();
    if (q.vertex_face && b.u0 + b.v0 > 1) continue;  // outside the triangle
    if (++r.boxes > p.max_boxes) {
      r.contact = r.capped = true, r.toi_s = b.t0;
      return r;
    }
    for (size_t i = 0; i < 4; ++i) x0[i] = at(q.m[i], b.t0), x1[i] = at(q.m[i], b.t1);
    // Corner c: bit 0 the time, bit 1 u, bit 2 v.
    for (int c = 0; c < 8; ++c) f[size_t(c)] = q.gap(c & 1 ? x1 : x0, c & 2 ? b.u1 : b.u0, c & 4 ? b.v1 : b.v0);
    Vec3 lo = f[0], hi = f[0];
    for (const Vec3& y : f) lo = lo.cwiseMin(y), hi = hi.cwiseMax(y);
    if ((lo.array() > reach.array()).any() || (hi.array() < -reach.array()).any()) continue;
    // Where only the rounding bound kept the box (a side of axis k within it of the separation), its
    // corners decide exactly: all beyond the separation on that side drops it.
    const auto beyond_exactly = [&](int k, double side) {
      if ((side > 0 ? lo[k] : -hi[k]) <= p.separation_m - rounding[k]) return false;
      for (int c = 0; c < 8; ++c)
        if (side * q.exact_sign(k, c & 1 ? b.t1 : b.t0, c & 2 ? b.u1 : b.u0, c & 4 ? b.v1 : b.v0,
                                side * p.separation_m) <= 0)
          return false;
      return true;
    };
    bool excluded = false;
    for (int k = 0; k < 3 && p.exact_corners && !excluded; ++k) excluded = beyond_exactly(k, 1) || beyond_exactly(k, -1);
    if (excluded) continue;
    if (((hi - lo).array() < p.tolerance_m).all()) {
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
    if (d == 0) lower.t1 = upper.t0 = 0.5 * (b.t0 + b.t1);
    else if (d == 1) lower.u1 = upper.u0 = 0.5 * (b.u0 + b.u1);
    else lower.v1 = upper.v0 = 0.5 * (b.v0 + b.v1);
    boxes.push(lower), boxes.push(upper);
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
