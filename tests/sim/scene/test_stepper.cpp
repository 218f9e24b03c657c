// The one stepper (sim/scene/stepper.h): it owns time (step count x dt, so
// a long run does not drift as a sum of dt does), hands each substep the
// head's poses at its start and end, adds nothing to the integrator's step,
// and counts hair pairs per substep or once a frame as asked.
#include "sim/scene/stepper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/physics/strands.h"

using namespace hairlod;

namespace {

// A head turning about +Y at 2 rad/s.
Eigen::Isometry3d turning(double t) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(2.0 * t, Eigen::Vector3d::UnitY()));
}

StepperSetup setup_with(const HairPhysics& physics, double dt, int substeps) {
  StepperSetup s;
  s.integrator = Integrator::ftl;
  s.in.physics = &physics, s.in.dt = dt;
  s.substeps = substeps;
  return s;
}

}  // namespace

TEST(Stepper, TimeIsTheStepCountTimesDtWithoutDrift) {
  const HairPhysics physics;
  const double dt = 1.0 / 3000;  // not a binary fraction: a sum of dt drifts
  std::vector<double> asked;
  Stepper stepper(setup_with(physics, dt, 10), [&](double t) {
    asked.push_back(t);
    return turning(t);
  });
  HairState s = test::hanging_strands(2, 8);
  double summed = 0;
  for (int f = 0; f < 3000; ++f) {
    stepper.frame(s);
    for (int k = 0; k < 10; ++k) summed += dt;
  }
  EXPECT_EQ(stepper.steps(), 30000);
  EXPECT_EQ(stepper.t_s(), 30000 * dt);
  EXPECT_NE(summed, 30000 * dt) << "the test needs a dt whose sum drifts";
  // Each substep asked for its start and end: k dt and (k + 1) dt, exactly.
  ASSERT_EQ(asked.size(), 60000u);
  for (long k = 0; k < 30000; ++k) {
    ASSERT_EQ(asked[size_t(2 * k)], double(k) * dt) << k;
    ASSERT_EQ(asked[size_t(2 * k + 1)], double(k + 1) * dt) << k;
  }
}

TEST(Stepper, AFrameIsTheIntegratorsStepsWithTheHeadsPoses) {
  const HairPhysics physics;
  const double dt = 1e-3;
  HairState by_stepper = test::hanging_strands(5, 20), by_hand = by_stepper;
  Stepper stepper(setup_with(physics, dt, 4), turning);
  for (int f = 0; f < 25; ++f) stepper.frame(by_stepper);

  StepInputs in;
  in.physics = &physics, in.dt = dt;
  StepScratch scratch;
  for (int k = 0; k < 100; ++k) {
    in.pose0 = turning(k * dt), in.pose1 = turning((k + 1) * dt);
    step(Integrator::ftl, by_hand, in, scratch);
  }
  EXPECT_EQ(by_stepper.x, by_hand.x);
  EXPECT_EQ(by_stepper.v, by_hand.v);
  // The roots went round with the head: the stepper really moved it.
  EXPECT_GT((by_stepper.x[0] - test::hanging_strands(5, 20).x[0]).norm(), 1e-3);
}

TEST(Stepper, HairPairsAreCountedPerSubstepOrOnceAFrame) {
  HairPhysics physics;
  physics.gravity_mps2 = 0;  // the strands stay where they are: the same pairs every substep
  // Two strands 1 mm apart, side by side.
  std::vector<Eigen::Vector3d> a, b;
  for (int k = 0; k < 10; ++k) a.push_back({0, -0.01 * k, 0}), b.push_back({0.001, -0.01 * k, 0});
  HairState two = test::one_strand(a, 0.01, 1e-4);
  const HairState other = test::one_strand(b, 0.01, 1e-4);
  two.x.insert(two.x.end(), other.x.begin(), other.x.end());
  two.v.insert(two.v.end(), other.v.begin(), other.v.end());
  two.root_head.push_back(other.root_head[0]), two.normal_head.push_back(other.normal_head[0]);

  StepperSetup each = setup_with(physics, 1e-3, 3);
  each.integrator = Integrator::paper;
  each.in.response = ContactResponse::paper;  // velocities only: the masses stay close
  each.hair = BroadPhase::exhaustive;
  each.hair_tolerance_m = 0.002;
  StepperSetup once = each;
  once.hair_once_per_frame = true;
  const auto still = [](double) { return Eigen::Isometry3d::Identity(); };
  HairState s1 = two, s2 = two;
  const FrameStats per_substep = Stepper(each, still).frame(s1);
  const FrameStats per_frame = Stepper(once, still).frame(s2);
  EXPECT_EQ(per_frame.hair_pairs, 10);  // each mass beside its twin on the other strand
  EXPECT_EQ(per_substep.hair_pairs, 3 * per_frame.hair_pairs);
}
