#pragma once
// The least model a camera path needs (issue 7's `hairsim plan`): for
// camera samples along the scene's path, which representation and how many
// simulated skeletons each region of the head needs so that the picture
// stays within an image error budget of the all-strands picture, and what
// that saves.
//
//   reference   the scene's hair.strands skeletons simulated, drawn as strands
//   candidates  G simulated skeletons (G = the reference count divided by
//               the divisors after the first, 1) drawn as
//                 strands   all reference strands, interpolated from the G
//                           guides (sim/lod/guide_interpolation.h)
//                 clusters  one textured cluster per skeleton
//                 strips    one subdivided strip per skeleton
//               clusters and strips sized to the G roots' spacing
//               (lod_style_for); the guides are the first G of the
//               reference's seeded root order, so a subset of its roots
//   regions     the scalp cut into azimuth sectors around the head's
//               vertical axis (front first, then clockwise seen from above)
//   error       image_error (render/image_error.h) of the picture with one
//               region at a candidate, the others at the reference; and of
//               the whole head at a candidate
//   cost        measured, per frame: the candidate's simulation (one run of
//               the scene per guide count) plus building its geometry
//               (interpolation, surfaces, vertex buffers), shared out to
//               regions by their share of the reference's roots. Drawing
//               time is measured too but not counted: this machine draws
//               with llvmpipe, not a GPU.
//   choice      per sample, the regions' candidates minimising
//               sum(cost) + lambda sum(error) for the least lambda whose
//               predicted error (the regions' errors summed) is within
//               the budget; the chosen mix is then rendered and its
//               measured error checked, lambda raised until it holds (at
//               worst every region at the reference, error 0); a single
//               candidate for the whole head replaces the mix when its
//               measured error is within the budget and it costs less.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gl/read_package.h"
#include "io/write_png.h"
#include "sim/lod/lod_select.h"
#include "sim/scene/scene.h"

namespace hairlod {

struct PlanRequest {
  Scene scene;                           // hair.strands: the reference count
  double budget = 0.03;                  // image error, 0 .. 1
  int samples = 5;                       // camera samples, evenly over the run (first and last frames included)
  int regions = 4;                       // 1 .. 8 azimuth sectors
  std::vector<int> divisors = {1, 4, 16, 64};  // guide counts: reference / divisor (at least 8)
};

struct PlanCandidate {
  HairLevel level = HairLevel::strands;
  int guides = 0;
  double sim_ms = 0, build_ms = 0, draw_ms = 0;  // per frame; build and draw averaged over the samples
  double cost_ms() const { return sim_ms + build_ms; }
};

struct PlanSample {
  int frame = 0;
  double t_s = 0, distance_m = 0;  // camera to its target
  std::vector<double> whole_error;                // per candidate
  std::vector<std::vector<double>> region_error;  // [region][candidate]
  std::vector<int> choice;                        // candidate per region
  double predicted_error = 0, plan_error = 0;     // summed region errors; the plan's picture, measured
  double plan_cost_ms = 0, reference_cost_ms = 0;
  RgbaImage reference_image, plan_image;
  std::vector<RgbaImage> whole_images;            // per candidate
};

struct PlanResult {
  int reference_strands = 0, masses = 0;
  double budget = 0;
  std::vector<std::string> region_names;
  std::vector<double> region_share;  // of the reference's roots
  std::vector<PlanCandidate> candidates;  // candidate 0: the reference
  std::vector<PlanSample> samples;
  std::string renderer;  // GL_RENDERER
};

// progress(message) for every stage. Throws Error for a bad request.
PlanResult plan_levels(const PlanRequest& request, const Package& package,
                       const std::function<void(const std::string&)>& progress);

}  // namespace hairlod
