// Hair-hair continuous contact (sim/physics/hair_crossings.h): a strand
// swung through another at 1 to 50 m/s. The referee counts crossings on its
// own: a segment pair whose signed volume changes sign within a substep (256
// samples of the linear motion, the change bisected) while the two lines
// meet inside both segments there. A strand kept from passing is carried
// with the head (here still) and takes its velocity, so it stops where it
// meets the other, once. With the discrete contact alone the fast strand
// passes through; with the continuous check, never.
#include "sim/physics/hair_crossings.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>

#include "sim/physics/hair_contact.h"
#include "sim/physics/integrators.h"

using namespace hairlod;
using V = Eigen::Vector3d;

namespace {

constexpr int kMasses = 20;
constexpr double kRest = 0.005;

// Strand A hangs along -Y from the origin; strand B lies along +X at y = -5 cm, z = 3 cm, from a root
// 5 cm before A, and turns about its root towards -Z at `speed_mps` where it passes over A.
HairState crossing_strands(double speed_mps) {
  HairState s;
  s.masses_per_strand = kMasses, s.rest_length_m = kRest, s.mass_kg = 1e-5;
  const V root_a(0, 0, 0), root_b(-0.05, -0.05, 0.03);
  for (int m = 0; m < kMasses; ++m) s.x.push_back(root_a - m * kRest * V::UnitY()), s.v.push_back(V::Zero());
  for (int m = 0; m < kMasses; ++m)
    s.x.push_back(root_b + m * kRest * V::UnitX()), s.v.push_back(-speed_mps * (m * kRest / 0.05) * V::UnitZ());
  s.root_head = {root_a, root_b};
  s.normal_head = {V::UnitY(), V::UnitY()};
  return s;
}

double volume(const V& a0, const V& a1, const V& b0, const V& b1) { return (a1 - a0).dot((b0 - a0).cross(b1 - a0)); }

// Whether segments a and b, each end moving linearly from *s to *e, pass through each other.
bool crosses(const std::array<V, 4>& s, const std::array<V, 4>& e) {
  const auto at = [&](double t) {
    std::array<V, 4> x;
    for (size_t k = 0; k < 4; ++k) x[k] = s[k] + t * (e[k] - s[k]);
    return x;
  };
  const auto vol = [&](double t) {
    const auto x = at(t);
    return volume(x[0], x[1], x[2], x[3]);
  };
  constexpr int kSamples = 256;
  for (int k = 0; k < kSamples; ++k) {
    double lo = double(k) / kSamples, hi = double(k + 1) / kSamples;
    const double vlo = vol(lo), vhi = vol(hi);
    if (vlo == 0 || !(vlo < 0 ? vhi >= 0 : vhi <= 0)) continue;  // no change of sign from a side
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      (vol(mid) * vlo < 0 ? hi : lo) = mid;
    }
    // Where the lines meet (they are coplanar here): both parameters inside [0, 1]?
    const auto x = at(0.5 * (lo + hi));
    const V da = x[1] - x[0], db = x[3] - x[2], r = x[0] - x[2];
    const double a = da.dot(da), b = da.dot(db), c = db.dot(db), d = da.dot(r), f = db.dot(r), den = a * c - b * b;
    if (den <= 1e-12 * a * c) continue;  // parallel: no crossing of lines
    const double u = (b * f - c * d) / den, w = (a * f - b * d) / den;
    if (u >= 0 && u <= 1 && w >= 0 && w <= 1) return true;
  }
  return false;
}

int crossings(const HairState& s, const std::vector<V>& start) {
  int n = 0;
  for (int i = 1; i < kMasses; ++i)
    for (int j = kMasses + 1; j < 2 * kMasses; ++j) {
      const std::array<V, 4> a = {start[size_t(i - 1)], start[size_t(i)], start[size_t(j - 1)], start[size_t(j)]};
      const std::array<V, 4> b = {s.x[size_t(i - 1)], s.x[size_t(i)], s.x[size_t(j - 1)], s.x[size_t(j)]};
      n += crosses(a, b);
    }
  return n;
}

struct Swing {
  int crossings = 0, stopped = 0;
  double longest = 0;  // largest segment length over the rest length
};

// 100 substeps of 1 ms: ftl, the discrete hair response before each (projection, uniform grid, 2 mm),
// and with `continuous` the crossing check after it.
Swing swing(double speed_mps, bool continuous) {
  HairState s = crossing_strands(speed_mps);
  HairPhysics p;
  p.gravity_mps2 = 0;
  StepInputs in;
  in.physics = &p, in.dt = 1e-3;
  StepScratch scratch;
  Swing r;
  for (int k = 0; k < 100; ++k) {
    const std::vector<V> start = s.x;
    resolve_hair_contacts(s, in, BroadPhase::uniform_grid, 0.002);
    step(Integrator::ftl, s, in, scratch);
    if (continuous) r.stopped += prevent_crossings(s, start, Eigen::Isometry3d::Identity(), in.dt).stopped;
    r.crossings += crossings(s, start);
    for (size_t i = 1; i < s.x.size(); ++i)
      if (!s.is_root(i)) r.longest = std::max(r.longest, (s.x[i] - s.x[i - 1]).norm() / kRest);
  }
  return r;
}

}  // namespace

TEST(HairCrossings, TheRefereeSeesTwoSegmentsPassThroughEachOther) {
  EXPECT_TRUE(crosses({V(-1, 0, 0), V(1, 0, 0), V(0, -1, 1), V(0, 1, 1)}, {V(-1, 0, 0), V(1, 0, 0), V(0, -1, -1), V(0, 1, -1)}));
  EXPECT_FALSE(crosses({V(-1, 0, 0), V(1, 0, 0), V(2, -1, 1), V(2, 1, 1)}, {V(-1, 0, 0), V(1, 0, 0), V(2, -1, -1), V(2, 1, -1)}));
}

TEST(HairCrossings, NoStrandPassesThroughAnotherAtOneToFiftyMetresASecond) {
  for (const double speed : {1.0, 5.0, 20.0, 50.0}) {
    const Swing discrete = swing(speed, false), continuous = swing(speed, true);
    std::printf("%4.0f m/s: crossings %d discrete, %d continuous (%d strands carried); longest segment %.6f x rest\n",
                speed, discrete.crossings, continuous.crossings, continuous.stopped, continuous.longest);
    EXPECT_EQ(continuous.crossings, 0) << speed;
    EXPECT_LE(continuous.longest, 1 + 1e-9) << speed;  // taken back along lines: shorter, never longer
    if (speed >= 20) {
      EXPECT_GT(discrete.crossings, 0) << speed << " m/s: the discrete contact should miss this, or the test shows nothing";
    }
  }
}
