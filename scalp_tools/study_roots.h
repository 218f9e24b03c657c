#pragma once
// Study: does remeshing stop roots stacking? For each head, the uniformity of
// the root set on {the input's own scalp triangles, the remeshed scalp with
// the same triangle count} x {centroid, midpoint} x levels 1..max (every
// triangle to the same level, the paper's way), beside two baselines at the
// same counts on the same surface: uniform random points (CGAL
// sample_triangle_mesh) and a Poisson-disk set (sample elimination).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scalp_tools/root_uniformity.h"

namespace hairlod {

struct StudyHead {
  std::string name;
  std::filesystem::path path;
};

struct StudyParams {
  int max_level = 5;
  long long max_baseline_count = 600'000;  // baselines above this count are skipped (time, memory)
  unsigned seed = 1;
};

struct StudyRow {
  std::string head, scalp, method;  // scalp: input | remeshed; method: centroid | midpoint | random | poisson
  int level = -1;                   // -1 for baselines
  long long count = 0;
  Uniformity u;
  double seconds = 0;               // time to make the set
};

struct StudyHeadInfo {
  std::string name;
  long long input_faces = 0, remeshed_faces = 0;
  double input_min_angle_median = 0, remeshed_min_angle_median = 0;
  double input_min_angle_min = 0, remeshed_min_angle_min = 0;
  double area_m2 = 0;
};

struct StudyResult {
  std::vector<StudyRow> rows;
  std::vector<StudyHeadInfo> heads;
};

StudyResult study_roots(const std::vector<StudyHead>& heads, const StudyParams& params,
                        const std::function<void(const std::string&)>& progress = {});

}  // namespace hairlod
