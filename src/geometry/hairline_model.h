#pragma once
// Where hair grows: a hairline model in the head frame, the same for every
// head once its landmarks are known. Depth below the crown is measured in
// units of the skull cap's breadth S, so the model is scale-free:
//   t(p)   = (crown.y - p.y) / S                       depth below the crown
//   psi(p) = atan2(p.x - axis.x, p.z - axis.z)          azimuth, 0 front, +-pi back
//   B(psi) = back + (front - back) * ((1 + cos psi) / 2)^q
//   g(psi) = exp(-(|psi| - ear_azimuth)^2 / (2 ear_width^2))
//   T(psi) = B - max(0, B - ear_depth) * g                  hairline depth
//   margin(p) = T(psi(p)) - t(p)                             > 0 on the scalp
// T runs from the forehead hairline (front) over the temples, rises over the
// ears (a Gaussian notch down to ear_depth) and drops behind them to the nape.
#include <Eigen/Core>

namespace hairlod {

struct HeadLandmarks {
  Eigen::Vector3d crown = Eigen::Vector3d::Zero();  // top of the skull, on the vertical axis
  double cap_breadth_m = 0.15;                      // S: ear-free breadth of the skull cap
};

struct HairlineParams {
  double front_depth = 0.45;      // forehead hairline, in units of S below the crown (~7 cm)
  double back_depth = 1.25;       // nape (~18 cm)
  double shape_exponent = 1.0;    // q; below 1 the nape becomes a V (a kink the remesher cuts)
  double ear_depth = 0.55;        // hairline over the ears (~8 cm), above their tops
  double ear_azimuth_rad = 1.75;  // 100 degrees from the front
  double ear_width_rad = 0.28;    // 16 degrees
};

double hairline_depth(const HairlineParams& params, double psi);
double hairline_margin(const HairlineParams& params, const HeadLandmarks& head, const Eigen::Vector3d& p);

}  // namespace hairlod
