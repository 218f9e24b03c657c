// The force kernels (sim/physics/forces.h) against their formulas, on
// states small enough to check by hand.
#include "sim/physics/forces.h"

#include <gtest/gtest.h>

#include "strands.h"

using namespace hairlod;

namespace {

// One strand of three masses along +X, spacing given, at rest length L = 0.01.
HairState chain(double d1, double d2) {
  return test::one_strand({Eigen::Vector3d::Zero(), Eigen::Vector3d(d1, 0, 0), Eigen::Vector3d(d1 + d2, 0, 0)}, 0.01, 2e-5);
}

Eigen::Vector3d sum(const Forces& f) {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const auto& v : f) t += v;
  return t;
}

}  // namespace

TEST(Forces, GravityIsMassTimesGDownOnEveryMass) {
  const HairState s = test::hanging_strands(3, 10);
  HairPhysics p;
  Forces f(s.x.size(), Eigen::Vector3d::Zero());
  add_gravity(s, p, f);
  for (const auto& v : f) EXPECT_EQ(v, Eigen::Vector3d(0, -s.mass_kg * p.gravity_mps2, 0));
  // A range touches only its strands.
  Forces g(s.x.size(), Eigen::Vector3d::Zero());
  add_gravity(s, p, g, {1, 1});
  for (size_t i = 0; i < s.x.size(); ++i) EXPECT_EQ(g[i].y() != 0, i >= 10 && i < 20) << i;
}

TEST(Forces, ASpringPullsWithHookesLawAndItsDampingAlongTheSegment) {
  HairState s = chain(0.012, 0.01);  // first segment stretched 2 mm, second at rest
  HairPhysics p;
  p.stiffness_n_per_m = 500, p.spring_damping_n_s_per_m = 0.1;
  s.v[1] = Eigen::Vector3d(0.3, 0.7, 0);  // only the part along the segment (0.3) is damped
  Forces f(3, Eigen::Vector3d::Zero());
  add_springs(s, p, f);
  // Segment 0-1: k dx = 1 N, damping c (v1 - v0).u = 0.03 N, pulling 0 towards 1.
  EXPECT_NEAR(f[0].x(), 1.0 + 0.03, 1e-12);
  // Segment 1-2: at rest length, relative velocity -0.3 along u: damping -0.03 N on mass 1's side.
  EXPECT_NEAR(f[1].x(), -(1.0 + 0.03) + (-0.03), 1e-12);
  EXPECT_NEAR(f[2].x(), 0.03, 1e-12);
  EXPECT_NEAR(f[1].y(), 0, 1e-15);
  EXPECT_LT(sum(f).norm(), 1e-15);  // internal forces sum to zero
}

TEST(Forces, BendingIsZeroAtRestAndPushesAPairCloserThanTwoRestLengthsApart) {
  HairPhysics p;
  p.bending_n_per_m = 50;
  HairState s = chain(0.01, 0.01);
  Forces f(3, Eigen::Vector3d::Zero());
  add_bending(s, p, f);
  for (const auto& v : f) EXPECT_LT(v.norm(), 1e-15);
  s.x[2].x() = 0.018;  // masses 0 and 2 2 mm closer than 2 L
  add_bending(s, p, f);
  const double gap = 2 * s.rest_length_m - (s.x[2] - s.x[0]).norm();
  EXPECT_NEAR(f[0].x(), -p.bending_n_per_m * gap, 1e-12);  // pushed apart
  EXPECT_NEAR(f[2].x(), p.bending_n_per_m * gap, 1e-12);
  EXPECT_LT(sum(f).norm(), 1e-15);
}

TEST(Forces, AirFrictionOpposesTheVelocityRelativeToTheWind) {
  HairState s = chain(0.01, 0.01);
  HairPhysics p;
  p.air_friction_n_s_per_m = 2e-5, p.wind_mps = Eigen::Vector3d(1, 0, 0);
  s.v[2] = Eigen::Vector3d(0, -3, 0);
  Forces f(3, Eigen::Vector3d::Zero());
  add_air_friction(s, p, f);
  EXPECT_TRUE(f[2].isApprox(Eigen::Vector3d(2e-5, 6e-5, 0)));
  EXPECT_TRUE(f[1].isApprox(Eigen::Vector3d(2e-5, 0, 0)));
}

TEST(Forces, TotalForcesIsTheSumOfTheKernels) {
  HairState s = test::hanging_strands(2, 6);
  s.x[3] += Eigen::Vector3d(0.002, 0.001, -0.001);
  s.v[4] = Eigen::Vector3d(0.1, 0.2, 0.3);
  HairPhysics p;
  p.bending_n_per_m = 20, p.spring_damping_n_s_per_m = 0.05, p.wind_mps = Eigen::Vector3d(0, 0, 1);
  Forces total;
  total_forces(s, p, total);
  Forces parts(s.x.size(), Eigen::Vector3d::Zero());
  add_gravity(s, p, parts), add_springs(s, p, parts), add_bending(s, p, parts), add_air_friction(s, p, parts);
  ASSERT_EQ(total.size(), parts.size());
  for (size_t i = 0; i < parts.size(); ++i) EXPECT_LT((total[i] - parts[i]).norm(), 1e-15) << i;
}

TEST(Forces, EnergyAndStretchMatchTheirFormulas) {
  HairState s = chain(0.012, 0.01);
  s.v[2] = Eigen::Vector3d(0, 2, 0);
  HairPhysics p;
  p.stiffness_n_per_m = 500;
  // Kinetic m v^2 / 2, gravity m g y (all at y = 0), spring k dx^2 / 2.
  EXPECT_NEAR(total_energy(s, p), 0.5 * s.mass_kg * 4 + 0.5 * 500 * 0.002 * 0.002, 1e-12);
  EXPECT_NEAR(max_stretch(s), 0.2, 1e-12);
}
