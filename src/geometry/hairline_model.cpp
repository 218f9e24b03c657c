#include "geometry/hairline_model.h"

#include <algorithm>
#include <cmath>

namespace hairlod {

double hairline_depth(const HairlineParams& params, double psi) {
  const double w = std::pow(0.5 * (1.0 + std::cos(psi)), params.shape_exponent);
  const double base = params.back_depth + (params.front_depth - params.back_depth) * w;
  const double e = (std::abs(psi) - params.ear_azimuth_rad) / params.ear_width_rad;
  return base - std::max(0.0, base - params.ear_depth) * std::exp(-0.5 * e * e);
}

double hairline_margin(const HairlineParams& params, const HeadLandmarks& head, const Eigen::Vector3d& p) {
  const double t = (head.crown.y() - p.y()) / head.cap_breadth_m;
  const double psi = std::atan2(p.x() - head.crown.x(), p.z() - head.crown.z());
  return hairline_depth(params, psi) - t;
}

}  // namespace hairlod
