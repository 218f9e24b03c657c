// The run's referee frame after frame: masses newly beneath an open patch
// told by how they got there (sim/physics/accuracy.h, AccuracyTrack).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "sim/physics/accuracy.h"

namespace hairlod {
namespace {

// Three strands of a root and two masses beside a 2 x 2 square (z = 0,
// outside +z), seen from a centre far below it; the head moves up by 1
// between the two frames, so only the head frame's paths say what crossed
// the square.
TEST(AccuracyTrack, TellsMassesThatCameThroughAnOpenPatchFromThoseThatCameAroundItsBorderOrAfterTheirParent) {
  TriMesh square;
  square.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  square.faces = {{0, 1, 2}, {0, 2, 3}};
  AccuracyTrack track(AccuracyProbe(square, Eigen::Vector3d(0, 0, -10), 0.0));
  HairState s;
  s.masses_per_strand = 3, s.rest_length_m = 1, s.mass_kg = 1e-3;
  const Eigen::Vector3d root(5, 5, 1);
  using Strand = std::array<Eigen::Vector3d, 2>;
  const auto place = [&](const Eigen::Isometry3d& pose, const std::vector<Strand>& masses_head) {
    s.x.clear();
    for (const Strand& m : masses_head) s.x.push_back(pose * root), s.x.push_back(pose * m[0]), s.x.push_back(pose * m[1]);
    s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
  };
  const HairPhysics physics;
  const Eigen::Isometry3d still = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d up = still;
  up.translation() = Eigen::Vector3d(0, 0, 1);

  // Strand 0 above the square; strand 1 beside it under its plane (beyond the border), its tip above
  // the square; strand 2 above it.
  place(still, {{{{0, 0, 0.1}, {0, 0, 0.3}}}, {{{3, 0, -0.5}, {0.5, 0, 0.1}}}, {{{0, 0.5, 0.2}, {0, 0.5, 0.3}}}});
  const FrameAccuracy first = track.measure(s, still, physics);
  EXPECT_EQ(first.beneath, 0);
  EXPECT_EQ(first.entered_through + first.entered_around + first.entered_after_parent, 0);

  // Strand 0's first mass straight through the square (its parent the root); strand 1's first slid in
  // under it from beside its border and its tip went through after it; strand 2 stays.
  place(up, {{{{0, 0, -0.1}, {0, 0, 0.3}}}, {{{0.5, 0, -0.5}, {0.5, 0, -0.2}}}, {{{0, 0.5, 0.2}, {0, 0.5, 0.3}}}});
  const FrameAccuracy second = track.measure(s, up, physics);
  EXPECT_EQ(second.beneath, 3);
  EXPECT_EQ(second.beneath_masses, (std::vector<int>{1, 4, 5}));
  EXPECT_EQ(second.entered_through, 1);
  EXPECT_EQ(second.entered_around, 1);
  EXPECT_EQ(second.entered_after_parent, 1);

  // Still beneath, none newly.
  const FrameAccuracy third = track.measure(s, up, physics);
  EXPECT_EQ(third.beneath, 3);
  EXPECT_EQ(third.entered_through + third.entered_around + third.entered_after_parent, 0);
}

// A frame lists at most kListedBeneath masses, and counts them all.
TEST(AccuracyProbe, ListsTheFirstMassesBeneathAndCountsThemAll) {
  TriMesh square;
  square.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  square.faces = {{0, 1, 2}, {0, 2, 3}};
  const AccuracyProbe probe(square, Eigen::Vector3d(0, 0, -10), 0.0);
  HairState s;
  s.masses_per_strand = 2, s.rest_length_m = 1, s.mass_kg = 1e-3;
  const int strands = kListedBeneath + 20;
  for (int k = 0; k < strands; ++k) s.x.push_back({5, 5, 1}), s.x.push_back({0.5 * k / strands, 0, -0.2});
  s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
  const FrameAccuracy a = probe.measure(s, Eigen::Isometry3d::Identity(), HairPhysics{});
  EXPECT_EQ(a.beneath, strands);
  ASSERT_EQ(int(a.beneath_masses.size()), kListedBeneath);
  for (int k = 0; k < kListedBeneath; ++k) EXPECT_EQ(a.beneath_masses[size_t(k)], 2 * k + 1);
}

// Roots scattered 0.5-3 mm apart with their strands fanned apart, then the
// whole hair turned and moved 40 m away (roots move only with the head): the
// root pairs are those a brute-force count of the roots finds under the
// tolerance (less the referee's 0.1 %), each of them among the frame's pairs
// under the tolerance, and no mass beyond a root counts.
TEST(AccuracyProbe, CountsThePairsOfRootsUnderTheToleranceThatNoResponseCanPart) {
  TriMesh square;
  square.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  square.faces = {{0, 1, 2}, {0, 2, 3}};
  const double tol = 0.002;
  const AccuracyProbe probe(square, Eigen::Vector3d(0, 0, -10), tol);
  const Eigen::Isometry3d turned =
      Eigen::Translation3d(40, -3, 7) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  HairState s;
  s.masses_per_strand = 3, s.rest_length_m = 0.05, s.mass_kg = 1e-3;
  std::vector<Eigen::Vector3d> roots;
  for (int k = 0; k < 40; ++k) roots.push_back({0.0013 * (k % 8) + 0.0004 * (k % 3), 0.0017 * (k / 8), 0.0});
  roots.push_back(roots[5] + Eigen::Vector3d(0.0019995, 0, 0));  // inside the 0.1 % slack: not counted
  for (size_t k = 0; k < roots.size(); ++k) {
    const Eigen::Vector3d out(std::cos(0.3 * double(k)), std::sin(0.3 * double(k)), 1);  // fanned: apart beyond the root
    for (int m = 0; m < s.masses_per_strand; ++m) s.x.push_back(turned * (roots[k] + 0.05 * m * out));
  }
  s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
  int expected = 0;
  double closest = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < roots.size(); ++a)
    for (size_t b = a + 1; b < roots.size(); ++b) {
      const double d = (roots[a] - roots[b]).norm();
      if (d <= tol * (1 - 1e-3)) ++expected, closest = std::min(closest, d);
    }
  ASSERT_GT(expected, 20);
  const RootPairs r = probe.root_pairs(s);
  EXPECT_EQ(r.under_tolerance, expected);
  EXPECT_NEAR(r.closest_m, closest, 1e-12);
  const FrameAccuracy a = probe.measure(s, Eigen::Isometry3d::Identity(), HairPhysics{});
  EXPECT_EQ(a.pairs_under_tolerance, expected);  // the strands part beyond their roots
  const AccuracyProbe no_hair_collision(square, Eigen::Vector3d(0, 0, -10), 0.0);
  EXPECT_EQ(no_hair_collision.root_pairs(s).under_tolerance, 0);
}

}  // namespace
}  // namespace hairlod
