#pragma once
// The built-in default head: a smooth, closed head-and-neck surface that is
// star-shaped about the origin, so it is one radius function r(direction)
// and every question about it has an analytic answer:
//   inside(p)   <=>  |p| < r(p / |p|)
//   in_scalp(p) <=>  the hairline model below says the direction is scalp.
// The mesh is a geodesic sphere with each vertex d moved to r(d) d.
// Head frame: metres, +Y up, +Z front, origin at the cranium's centre.
#include <Eigen/Core>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct SyntheticHeadParams {
  // Cranium: an ellipsoid (semi-axes), adult proportions (breadth 15.6 cm, length 20 cm).
  Eigen::Vector3d cranium_semi_axes_m{0.078, 0.11, 0.10};
  // Neck: a vertical cylinder, its axis set back from the centre, cut flat
  // at the bottom; blended into the cranium by a smooth maximum.
  double neck_radius_m = 0.055;
  double neck_axis_z_m = -0.015;
  double neck_bottom_y_m = -0.20;
  double blend_exponent = 12;  // p-norm smooth max/min; higher = sharper junctions
  // Nose and ears: Gaussian bumps of the radius around a direction.
  double nose_height_m = 0.018, nose_width_rad = 0.16;
  double ear_height_m = 0.014, ear_width_rad = 0.14;
  // Hairline: a direction d is scalp when d.y > the hairline height, which
  // goes from the forehead (front) through the temples to the nape (back),
  // and it is not on an ear.
  double hairline_front = 0.35, hairline_back = -0.50;
  int subdivisions = 5;  // geodesic sphere: 20 * 4^n faces (5 -> 20480)
};

// Radius of the surface along unit direction `dir`.
double synthetic_head_radius(const SyntheticHeadParams& params, const Eigen::Vector3d& dir);
// Signed radial gap |p| - r(p/|p|): negative inside, positive outside.
double synthetic_head_radial_gap(const SyntheticHeadParams& params, const Eigen::Vector3d& p);
bool synthetic_head_contains(const SyntheticHeadParams& params, const Eigen::Vector3d& p);
// Whether the surface point in direction of p (any point but the origin) is scalp.
bool synthetic_head_in_scalp(const SyntheticHeadParams& params, const Eigen::Vector3d& p);

// The mesh, with parts "skin" (0) and "scalp" (1) by each face's centroid.
TriMesh make_synthetic_head(const SyntheticHeadParams& params = {});

}  // namespace hairlod
