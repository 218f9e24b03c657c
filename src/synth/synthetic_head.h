#pragma once
// The built-in default head: a smooth, closed head-and-neck surface that is
// star-shaped about the origin, so it is one radius function r(direction)
// and every question about it has an analytic answer:
//   inside(p)   <=>  |p| < r(p / |p|)
//   in_scalp(p) <=>  hairline_margin(p) > 0 with the head's exact landmarks.
// The mesh is a geodesic sphere with each vertex d moved to r(d) d.
// Head frame: metres, +Y up, +Z front, origin at the cranium's centre.
#include <Eigen/Core>

#include "geometry/hairline_model.h"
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
  // Hair grows where the hairline model (hairline_model.h) says, with the
  // landmarks computed exactly from the cranium (synthetic_head_landmarks).
  HairlineParams hairline;
  int subdivisions = 5;  // geodesic sphere: 20 * 4^n faces (5 -> 20480)
};

// Geodesic sphere of unit radius: an icosahedron, each face split 1-to-4
// `levels` times (20 * 4^levels faces).
void geodesic_sphere(int levels, std::vector<Eigen::Vector3d>& vertices, std::vector<Eigen::Vector3i>& faces);

// Radius of the surface along unit direction `dir`.
double synthetic_head_radius(const SyntheticHeadParams& params, const Eigen::Vector3d& dir);
// Signed radial gap |p| - r(p/|p|): negative inside, positive outside.
double synthetic_head_radial_gap(const SyntheticHeadParams& params, const Eigen::Vector3d& p);
bool synthetic_head_contains(const SyntheticHeadParams& params, const Eigen::Vector3d& p);
// Crown at the cranium's top; cap breadth S = 2 d*, where the ellipsoid's
// section at depth d* is 2 d* wide: d* = 2 a^2 b / (a^2 + b^2) (a breadth,
// b height semi-axis). The neck and bumps do not reach that high. Ears by
// find_ears on the analytic surface at 163 842 directions (~1 mm apart).
HeadLandmarks synthetic_head_landmarks(const SyntheticHeadParams& params);
// Whether surface point p is scalp: hairline_margin(p) > 0, with the landmarks above.
bool synthetic_head_in_scalp(const SyntheticHeadParams& params, const HeadLandmarks& landmarks, const Eigen::Vector3d& p);

// The mesh, with parts "skin" (0) and "scalp" (1) by each face's centroid.
TriMesh make_synthetic_head(const SyntheticHeadParams& params = {});

}  // namespace hairlod
