#include "geometry/hairline_model.h"

#include <algorithm>
#include <cmath>

namespace hairlod {

double hairline_depth(const HairlineParams& params, const Ear& ear, double psi) {
  const double w = std::pow(0.5 * (1.0 + std::cos(psi)), params.shape_exponent);
  const double base = params.back_depth + (params.front_depth - params.back_depth) * w;
  if (ear.finding == Ear::absent) return base;
  const EarSpan& span = ear.finding == Ear::found ? ear.span : params.typical_ear;
  const double a = std::abs(psi);
  const double outside = std::max({0.0, span.azimuth_min_rad - params.ear_margin_rad - a,
                                   a - span.azimuth_max_rad - params.ear_margin_rad}) / params.ear_falloff_rad;
  const double notch = span.top_depth - params.ear_clearance;
  return base - std::max(0.0, base - notch) * std::exp(-0.5 * outside * outside);
}

double hairline_margin(const HairlineParams& params, const HeadLandmarks& head, const Eigen::Vector3d& p) {
  const double t = (head.crown.y() - p.y()) / head.cap_breadth_m;
  const double psi = std::atan2(p.x() - head.crown.x(), p.z() - head.crown.z());
  return hairline_depth(params, head.ear[psi >= 0 ? 0 : 1], psi) - t;
}

}  // namespace hairlod
