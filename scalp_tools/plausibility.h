#pragma once
// Plausibility gates on a preprocessed head, before anything is written: a
// result outside human ranges is an error naming the measure, its value, the
// range and the likely cause (the CLI's --force writes it anyway, with the
// failures as warnings in the manifest). Landmarks are found on the isolated
// head in the head frame, in units of the skull cap's breadth S below the
// crown: the nose tip (the most prominent point of the midline profile's
// front 0.6-1.3 S down), the eyes (most frontal points 0.2 S either side of
// the midline, 0.12-0.32 S above the nose tip); the ears' tips are the
// landmarks' own (head_landmarks.h: find_ears).
#include <string>
#include <vector>

#include "scalp_tools/preprocess.h"

namespace hairlod {

struct PlausibilityLimits {
  double min_area_cm2 = 300, max_area_cm2 = 1400;  // adult scalps are 600-800 cm2
  double min_share = 0.15, max_share = 0.6;        // scalp area over the isolated head's
  double min_nose_clearance_m = 0.03;              // nose tip to the scalp
  double min_eye_clearance_m = 0.01;
  double min_ear_clearance_m = 0.005;
  double max_drop_below_ears = 0.8;                // scalp's lowest point below the ears' mean height, in S
  double max_hausdorff_m = 1.5e-3;                 // remeshed scalp to the input,
  double hausdorff_per_edge = 0.6;                 // or this times the target edge when that is larger
};

std::vector<Gate> check_plausibility(const PreprocessResult& result, const PlausibilityLimits& limits = {});

}  // namespace hairlod
