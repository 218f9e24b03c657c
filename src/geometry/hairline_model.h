#pragma once
// Where hair grows: a hairline model in the head frame, shaped by the head's
// landmarks. Depth below the crown is measured in units of the skull cap's
// breadth S, so the model is scale-free:
//   t(p)   = (crown.y - p.y) / S                       depth below the crown
//   psi(p) = atan2(p.x - axis.x, p.z - axis.z)          azimuth, 0 front, +-pi back
//   B(psi) = back + (front - back) * ((1 + cos psi) / 2)^q
//   g(psi) = exp(-(outside(|psi|, ear span widened by the margin))^2 / (2 falloff^2))
//   T(psi) = B - max(0, B - (ear top - clearance)) * g      hairline depth
//   margin(p) = T(psi(p)) - t(p)                             > 0 on the scalp
// T runs from the forehead hairline (front) down the temples to the
// sideburns, rises over each ear (a notch with a flat top over the ear's own
// span, clear of its top) and drops behind them to the nape. A side found to
// have no ear (a CT head, a smoothed scan) gets no notch; a side where the
// evidence is unclear gets a typical adult ear's.
#include <Eigen/Core>

namespace hairlod {

// Where an ear stands out from the side of the head, as the hairline sees it.
struct EarSpan {
  double azimuth_min_rad = 0, azimuth_max_rad = 0;  // |psi| span of the part standing out
  double top_depth = 0;                             // its highest point, in S below the crown
};

struct Ear {
  enum Finding { unclear, found, absent } finding = unclear;
  EarSpan span;                                   // when found
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();  // when found: the outermost point 0.55-1.0 S down
};

struct HeadLandmarks {
  Eigen::Vector3d crown = Eigen::Vector3d::Zero();  // top of the skull, on the vertical axis
  double cap_breadth_m = 0.15;                      // S: ear-free breadth of the skull cap
  Ear ear[2];                                       // [0] on +X (psi > 0), [1] on -X
};

struct HairlineParams {
  double front_depth = 0.45;      // forehead hairline, in units of S below the crown (~7 cm)
  double back_depth = 1.25;       // nape (~18 cm)
  double shape_exponent = 2.0;    // q: temples and sideburns down to ~0.9 S at 75 deg; below 1 the nape becomes a V
  double ear_clearance = 0.06;    // hairline above an ear's top (~1 cm)
  double ear_margin_rad = 0.21;   // an ear's span widened by 12 deg either side (where it joins the head)
  double ear_falloff_rad = 0.17;  // and falling off over 10 deg
  EarSpan typical_ear{1.40, 1.83, 0.67};  // 80-105 deg, top 0.67 S: where ears are unclear
};

double hairline_depth(const HairlineParams& params, const Ear& ear, double psi);
double hairline_margin(const HairlineParams& params, const HeadLandmarks& head, const Eigen::Vector3d& p);

}  // namespace hairlod
