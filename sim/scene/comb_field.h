#pragma once
// A comb field on the scalp: the direction hair is combed at each point, so a
// grown hairstyle has a shape that is a style and leaves the face clear
// (grow_skeletons.h, style "combed"). Tangent to the sphere about the drape
// centre through the point, it is the blend of
//   back      (0, -0.3, -1): away from the face, over the top and down the back
//   parting   +-X at a side parting (x = parting_x_m on top of the head),
//             falling off as exp(-|x - parting| / 3 cm) away from it
//   whorl     a swirl about the crown whorl (on the scalp, up and back),
//             weight exp(-|p - whorl|^2 / r^2), r = whorl_radius_m
// taken onto the tangent plane and normalised.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hairlod {

struct CombField {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the drape centre
  Eigen::Vector3d whorl = Eigen::Vector3d::Zero();   // on the scalp, head frame
  double parting_x_m = 0.025;
  double whorl_radius_m = 0.035;
};

// The whorl's direction from the drape centre: up and back (the usual crown whorl).
inline const Eigen::Vector3d kWhorlDirection = Eigen::Vector3d(0, 0.75, -0.66).normalized();

// Unit tangent direction the hair at p is combed in (head frame).
Eigen::Vector3d comb_direction(const CombField& field, const Eigen::Vector3d& p);

}  // namespace hairlod
