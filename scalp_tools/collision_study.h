#pragma once
// The collision study behind `scalp_tools compare-collision`: every method
// on every seeded query set, answers counted against the exact CGAL referee
// (TP/FP/FN/TN), depth and distance errors, queries per second, all in one
// run; FCL's and libccd's own answers counted the same way; the tunnelling
// test of discrete against continuous scalp collision.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "collision/point_scalp.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

struct CollisionStudyParams {
  int points_per_set = 10000;
  int segments_per_set = 10000;
  int masses_per_speed = 2000;
  std::vector<double> speeds_mps = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50};
  double dt_s = 1.0 / 60;
  double offset_m = 10000;       // the far copy of every set ("_10km")
  double contact_m = 0.001;      // segment-segment: "in contact" when closer than this
  double hair_tolerance_m = 0.002;  // broad phase: masses closer than this are a pair
  int strands = 100, masses_per_strand = 80;
  // 2 mm behind the surface and 0.1 mm in front count as on the plane, so a
  // mass resting on the scalp is a hit whatever the rounding (with 0 in
  // front, every point on the surface is a coin flip at the shell's face).
  ShellParams shell{0.002, 0.0001};
  std::vector<double> sdf_cells_m = {0.002, 0.001, 0.0005};
  std::vector<int> rectangle_faces = {4, 16, 64};
  uint32_t seed = 1;
  double min_timing_s = 0.2;     // each method's query loop repeats until this much time has passed
};

// One method on one query set.
struct StudyRow {
  std::string family;     // point_scalp, segment_box, segment_segment, broad_phase
  std::string name;       // method
  std::string query_set;
  bool exact = false;     // meant to be exact (its disagreements outside the band are bugs)
  bool paper = false;     // the paper's algorithm
  long long tp = 0, fp = 0, fn = 0, tn = 0;
  long long outside_band = 0;  // disagreements not explained by the tolerance band
  double queries_per_s = 0;
  double max_error_m = 0, mean_error_m = 0;  // depth (point_scalp) or distance (segment_segment) error on agreeing hits
  double build_s = 0;
  long long disagreements() const { return fp + fn; }
};

struct TunnelRow {
  std::string method;
  double speed_mps = 0;
  int masses = 0;
  int crossed = 0;       // paths the exact referee says cross the scalp
  int tunnelled = 0;     // crossed and not detected
  double tunnelled_fraction() const { return crossed ? double(tunnelled) / crossed : 0; }
};

struct CollisionStudy {
  std::vector<StudyRow> methods;  // ours and the paper's
  std::vector<StudyRow> fcl;      // FCL's (and libccd's) own answers against exact CGAL
  std::vector<TunnelRow> tunnelling;
  std::vector<nlohmann::json> disagreements;
  int scalp_faces = 0;
  double band_relative = 0;       // eps = band_relative * max(1, |coordinate|)
};

using Progress = std::function<void(const std::string&)>;
CollisionStudy run_collision_study(const TriMesh& scalp, const CollisionStudyParams& params, const Progress& progress);

}  // namespace hairlod
