#pragma once
// The head's rigid motion over time, from the scene's motion part.
//
// The package (head, scalp, roots) is in the head frame (+Y up, +Z front),
// and the head turns about that frame's origin: the origin is the pivot. A
// pose maps head to world: x_world = rotation * x_head + translation, so at
// rest (identity) the world frame is the head frame.
#include <Eigen/Geometry>

#include "sim/scene/scene.h"

namespace hairlod {

struct HeadPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // world_from_head's rotation
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // the pivot in the world
};

// The rigid velocity of the head: a point at x_world moves at
// linear_mps + angular_radps.cross(x_world - pose.translation).
struct HeadVelocity {
  Eigen::Vector3d linear_mps = Eigen::Vector3d::Zero();     // of the pivot
  Eigen::Vector3d angular_radps = Eigen::Vector3d::Zero();  // axis * rate, world frame
};

// R = Rz * Ry * Rx from XYZ Euler angles in degrees (x applied first).
Eigen::Matrix3d rotation_from_euler_deg(const Eigen::Vector3d& xyz_deg);

// The pose at time t_s:
//   none   identity;
//   shake  about +Y (a "no") by amplitude * sin(2 pi f t);
//   nod    about +X (a "yes") by amplitude * sin(2 pi f t);
//   turn   about +Y by amplitude * (1 - cos(2 pi f t)) / 2: out and back,
//          at identity again every 1/f seconds;
//   keyframes  rotation slerped between keyframe quaternions (the shorter
//          arc), translation linear; held before the first and after the last.
HeadPose head_pose(const MotionSpec& motion, double t_s);
// The same pose as the integrators take it (head -> world).
Eigen::Isometry3d world_from_head(const MotionSpec& motion, double t_s);

// The velocity at t_s by central differences over [t - h, t + h]: the
// pivot's displacement / 2h and the rotation vector of R(t+h) R(t-h)^T / 2h.
// Used to give hair roots the head's velocity.
HeadVelocity head_velocity(const MotionSpec& motion, double t_s, double h = 1e-4);

}  // namespace hairlod
