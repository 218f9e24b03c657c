#include "sim/scene/head_motion.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace hairlod {

namespace {

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

HeadPose preset_pose(const MotionSpec& m, double t_s) {
  const double phase = 2.0 * std::numbers::pi * m.frequency_hz * t_s;
  const double amplitude = radians(m.amplitude_deg);
  HeadPose pose;
  switch (m.preset) {
    case MotionPreset::none: break;
    case MotionPreset::shake:
      pose.rotation = Eigen::AngleAxisd(amplitude * std::sin(phase), Eigen::Vector3d::UnitY()).toRotationMatrix();
      break;
    case MotionPreset::nod:
      pose.rotation = Eigen::AngleAxisd(amplitude * std::sin(phase), Eigen::Vector3d::UnitX()).toRotationMatrix();
      break;
    case MotionPreset::turn:
      pose.rotation =
          Eigen::AngleAxisd(amplitude * (1.0 - std::cos(phase)) / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
      break;
  }
  return pose;
}

HeadPose keyframe_pose(const std::vector<Keyframe>& keys, double t_s) {
  // The first keyframe after t; hold the ends.
  const auto next = std::upper_bound(keys.begin(), keys.end(), t_s,
                                     [](double t, const Keyframe& k) { return t < k.t_s; });
  if (next == keys.begin() || next == keys.end()) {
    const Keyframe& k = next == keys.begin() ? keys.front() : keys.back();
    return {rotation_from_euler_deg(k.rotation_deg), k.translation_m};
  }
  const Keyframe& a = *(next - 1);
  const Keyframe& b = *next;
  const double u = (t_s - a.t_s) / (b.t_s - a.t_s);
  const Eigen::Quaterniond qa(rotation_from_euler_deg(a.rotation_deg));
  const Eigen::Quaterniond qb(rotation_from_euler_deg(b.rotation_deg));
  return {qa.slerp(u, qb).toRotationMatrix(), (1.0 - u) * a.translation_m + u * b.translation_m};
}

}  // namespace

Eigen::Matrix3d rotation_from_euler_deg(const Eigen::Vector3d& xyz_deg) {
  return (Eigen::AngleAxisd(radians(xyz_deg.z()), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(radians(xyz_deg.y()), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(radians(xyz_deg.x()), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

HeadPose head_pose(const MotionSpec& motion, double t_s) {
  return motion.keyframes.empty() ? preset_pose(motion, t_s) : keyframe_pose(motion.keyframes, t_s);
}

HeadVelocity head_velocity(const MotionSpec& motion, double t_s, double h) {
  assert(h > 0.0);
  const HeadPose before = head_pose(motion, t_s - h);
  const HeadPose after = head_pose(motion, t_s + h);
  // R(t+h) R(t-h)^T is the world-frame rotation over 2h; its angle-axis,
  // divided by 2h, is the angular velocity (exact for a constant rate).
  const Eigen::AngleAxisd turn(Eigen::Matrix3d(after.rotation * before.rotation.transpose()));
  return {(after.translation - before.translation) / (2.0 * h), turn.axis() * turn.angle() / (2.0 * h)};
}

Eigen::Isometry3d world_from_head(const MotionSpec& motion, double t_s) {
  const HeadPose p = head_pose(motion, t_s);
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = p.rotation, x.translation() = p.translation;
  return x;
}

}  // namespace hairlod
