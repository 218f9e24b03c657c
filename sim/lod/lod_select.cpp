#include "sim/lod/lod_select.h"

#include <cmath>

namespace hairlod {
namespace {

// The level for a measure that grows with coarseness, two thresholds
// (finest -> middle at t1, middle -> coarsest at t2 > t1), hysteresis h: a
// threshold moves away from the current level by the fraction h.
HairLevel with_hysteresis(double m, HairLevel current, double t1, double t2, double h) {
  const int cur = int(current);
  const auto crossed = [&](double threshold, int boundary) {  // is m past the boundary between levels boundary-1 and boundary?
    const double shifted = cur >= boundary ? threshold * (1 - h) : threshold * (1 + h);
    return m >= shifted;
  };
  return crossed(t2, 2) ? HairLevel::strips : crossed(t1, 1) ? HairLevel::clusters : HairLevel::strands;
}

}  // namespace

const char* hair_level_name(HairLevel l) {
  switch (l) {
    case HairLevel::strands: return "strands";
    case HairLevel::clusters: return "clusters";
    case HairLevel::strips: return "strips";
  }
  return "?";
}

HairLevel level_by_distance(double distance_m, HairLevel current, const LevelThresholds& t) {
  return with_hysteresis(distance_m, current, t.clusters_from_m, t.strips_from_m, t.hysteresis);
}

double projected_width_px(double width_m, double distance_m, double fov_y_rad, int viewport_px) {
  return width_m * viewport_px / (2 * distance_m * std::tan(fov_y_rad / 2));
}

HairLevel level_by_width(double width_px, HairLevel current, const LevelThresholds& t) {
  // Coarseness grows as the width shrinks: on 1 / width the thresholds ascend.
  return with_hysteresis(1 / width_px, current, 1 / t.strands_from_px, 1 / t.clusters_from_px, t.hysteresis);
}

}  // namespace hairlod
