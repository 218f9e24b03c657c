#pragma once
// Which representation to draw (the paper: the level switches with viewing
// distance), chosen per hair region every frame:
//   by distance          strands nearer than `clusters_from_m`, clusters up
//                        to `strips_from_m`, strips beyond
//   by projected width   a cluster's width on screen in pixels (a
//                        perspective camera): strands while it covers at
//                        least `strands_from_px`, clusters down to
//                        `clusters_from_px`, strips below
// Both with hysteresis: leaving the current level needs the measure to pass
// its threshold by the fraction `hysteresis`, so a camera resting on a
// threshold does not make the hair flicker between two levels.
namespace hairlod {

enum class HairLevel { strands, clusters, strips };  // finest to coarsest
const char* hair_level_name(HairLevel l);           // "strands", "clusters", "strips"

// Both choices' thresholds (the scene's render section holds one).
struct LevelThresholds {
  double clusters_from_m = 1.5, strips_from_m = 4.0;  // by distance: strips_from_m > clusters_from_m
  double strands_from_px = 24, clusters_from_px = 4;  // by width: clusters_from_px < strands_from_px
  double hysteresis = 0.1;                            // [0, 0.5)
  bool operator==(const LevelThresholds&) const = default;
};

HairLevel level_by_distance(double distance_m, HairLevel current, const LevelThresholds& t = {});

// Width in pixels of something `width_m` across, `distance_m` away, under a
// vertical field of view `fov_y_rad` on a viewport `viewport_px` high.
double projected_width_px(double width_m, double distance_m, double fov_y_rad, int viewport_px);

HairLevel level_by_width(double width_px, HairLevel current, const LevelThresholds& t = {});

}  // namespace hairlod
