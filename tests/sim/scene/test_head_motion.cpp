#include "sim/scene/head_motion.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

using namespace hairlod;

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d about(const Eigen::Vector3d& axis, double deg) {
  return Eigen::AngleAxisd(deg * kPi / 180.0, axis.normalized()).toRotationMatrix();
}

MotionSpec preset(MotionPreset p, double amplitude_deg = 30.0, double frequency_hz = 1.0) {
  MotionSpec m;
  m.preset = p;
  m.amplitude_deg = amplitude_deg;
  m.frequency_hz = frequency_hz;
  return m;
}

// Seeded keyframes with rotations about every axis and a translation.
MotionSpec random_keyframes(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-60.0, 60.0), offset(-0.1, 0.1);
  MotionSpec m;
  for (int i = 0; i < 5; ++i)
    m.keyframes.push_back({0.5 * i, {angle(rng), angle(rng), angle(rng)}, {offset(rng), offset(rng), offset(rng)}});
  return m;
}

Eigen::Vector3d world(const HeadPose& pose, const Eigen::Vector3d& p_head) {
  return pose.rotation * p_head + pose.translation;
}

}  // namespace

TEST(HeadMotion, NoneIsTheIdentity) {
  for (double t : {-1.0, 0.0, 0.37, 10.0}) {
    const HeadPose pose = head_pose(preset(MotionPreset::none), t);
    EXPECT_TRUE(pose.rotation.isApprox(Eigen::Matrix3d::Identity(), 0.0)) << t;
    EXPECT_EQ(pose.translation, Eigen::Vector3d::Zero());
    const HeadVelocity v = head_velocity(preset(MotionPreset::none), t);
    EXPECT_EQ(v.linear_mps, Eigen::Vector3d::Zero());
    EXPECT_EQ(v.angular_radps, Eigen::Vector3d::Zero());
  }
}

TEST(HeadMotion, ShakeAndNodPeakAtAQuarterPeriodAboutTheirAxes) {
  const double f = 2.0;
  const HeadPose shake = head_pose(preset(MotionPreset::shake, 30.0, f), 1.0 / (4.0 * f));
  EXPECT_TRUE(shake.rotation.isApprox(about(Eigen::Vector3d::UnitY(), 30.0), 1e-12));
  // The face (+Z) turns towards +X: a "no".
  EXPECT_GT((shake.rotation * Eigen::Vector3d::UnitZ()).x(), 0.49);
  const HeadPose nod = head_pose(preset(MotionPreset::nod, 20.0, f), 1.0 / (4.0 * f));
  EXPECT_TRUE(nod.rotation.isApprox(about(Eigen::Vector3d::UnitX(), 20.0), 1e-12));
  // At three quarters the shake is at the other side.
  EXPECT_TRUE(head_pose(preset(MotionPreset::shake, 30.0, f), 3.0 / (4.0 * f))
                  .rotation.isApprox(about(Eigen::Vector3d::UnitY(), -30.0), 1e-12));
}

TEST(HeadMotion, TurnGoesOutAndReturnsToIdentityEveryPeriod) {
  const double f = 0.5;
  const MotionSpec m = preset(MotionPreset::turn, 45.0, f);
  EXPECT_TRUE(head_pose(m, 0.0).rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(head_pose(m, 0.5 / f).rotation.isApprox(about(Eigen::Vector3d::UnitY(), 45.0), 1e-12));
  EXPECT_TRUE(head_pose(m, 1.0 / f).rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_FALSE(head_pose(m, 0.25 / f).rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-3));
}

TEST(HeadMotion, EulerAnglesApplyXThenYThenZ) {
  // Rx keeps +X, then Rz(90) takes it to +Y; the other order would give +Z.
  const Eigen::Matrix3d r = rotation_from_euler_deg({90, 0, 90});
  EXPECT_TRUE((r * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(r.isApprox(about(Eigen::Vector3d::UnitZ(), 90) * about(Eigen::Vector3d::UnitX(), 90), 1e-12));
}

TEST(HeadMotion, KeyframesInterpolateAndHoldOutside) {
  MotionSpec m;
  m.keyframes = {{1.0, {0, 0, 0}, {0, 0, 0}}, {3.0, {0, 90, 0}, {0.2, 0.0, -0.1}}};
  const HeadPose mid = head_pose(m, 2.0);
  EXPECT_TRUE(mid.rotation.isApprox(about(Eigen::Vector3d::UnitY(), 45.0), 1e-12));
  EXPECT_TRUE(mid.translation.isApprox(Eigen::Vector3d(0.1, 0.0, -0.05), 1e-12));
  const HeadPose quarter = head_pose(m, 1.5);
  EXPECT_TRUE(quarter.rotation.isApprox(about(Eigen::Vector3d::UnitY(), 22.5), 1e-12));

  for (double t : {-5.0, 0.0, 1.0}) {
    EXPECT_TRUE(head_pose(m, t).rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12)) << t;
    EXPECT_TRUE(head_pose(m, t).translation.isZero(0.0)) << t;
  }
  for (double t : {3.0, 3.5, 100.0}) {
    EXPECT_TRUE(head_pose(m, t).rotation.isApprox(about(Eigen::Vector3d::UnitY(), 90.0), 1e-12)) << t;
    EXPECT_TRUE(head_pose(m, t).translation.isApprox(Eigen::Vector3d(0.2, 0.0, -0.1), 1e-12)) << t;
  }
  // While held the head is still.
  EXPECT_TRUE(head_velocity(m, 10.0).angular_radps.isZero(1e-9));
  EXPECT_TRUE(head_velocity(m, 10.0).linear_mps.isZero(1e-9));
}

TEST(HeadMotion, ASingleKeyframeIsAFixedPose) {
  MotionSpec m;
  m.keyframes = {{2.0, {10, 20, 30}, {0.0, 0.05, 0.0}}};
  for (double t : {0.0, 2.0, 7.0}) {
    EXPECT_TRUE(head_pose(m, t).rotation.isApprox(rotation_from_euler_deg({10, 20, 30}), 1e-12));
    EXPECT_TRUE(head_pose(m, t).translation.isApprox(Eigen::Vector3d(0.0, 0.05, 0.0), 1e-12));
  }
}

TEST(HeadMotion, ShakeAngularVelocityAtRestPoseIsTheAnalyticRate) {
  const double f = 1.5, amplitude_deg = 30.0;
  const HeadVelocity v = head_velocity(preset(MotionPreset::shake, amplitude_deg, f), 0.0);
  const double rate = amplitude_deg * kPi / 180.0 * 2.0 * kPi * f;  // d/dt of a sin(2 pi f t) at 0
  EXPECT_TRUE(v.angular_radps.isApprox(Eigen::Vector3d(0, rate, 0), 1e-6)) << v.angular_radps.transpose();
}

// The rigid velocity field linear + w x (x - pivot) must match a finite
// difference of a head point's world position, for presets and keyframes.
TEST(HeadMotion, PointVelocityMatchesAFiniteDifferenceOfThePose) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-0.12, 0.12), time(0.05, 1.95);
  const std::vector<MotionSpec> motions = {preset(MotionPreset::shake, 30, 1.3), preset(MotionPreset::nod, 25, 0.7),
                                           preset(MotionPreset::turn, 60, 0.9), random_keyframes(1),
                                           random_keyframes(2)};
  for (const MotionSpec& m : motions) {
    for (int i = 0; i < 50; ++i) {
      double t = time(rng);
      if (!m.keyframes.empty() && std::fmod(t, 0.5) < 0.01) t += 0.02;  // off the kinks at keyframes
      const Eigen::Vector3d p_head(coord(rng), coord(rng), coord(rng));
      const HeadPose pose = head_pose(m, t);
      const HeadVelocity v = head_velocity(m, t);
      const Eigen::Vector3d x = world(pose, p_head);
      const Eigen::Vector3d predicted = v.linear_mps + v.angular_radps.cross(x - pose.translation);
      const double dt = 1e-6;
      const Eigen::Vector3d measured =
          (world(head_pose(m, t + dt), p_head) - world(head_pose(m, t - dt), p_head)) / (2 * dt);
      EXPECT_LT((predicted - measured).norm(), 1e-6 * (1.0 + measured.norm())) << "t " << t << " predicted "
                                                                               << predicted.transpose() << " measured "
                                                                               << measured.transpose();
    }
  }
}
