#pragma once
// A scene run: the hair grown and settled on the package's still head
// (sim/scene/scene_sim.h), then the scene's motion, integrator, forces and
// collisions frame after frame. Every kept frame goes to `keep` as it is
// made (the caller writes or renders it; nothing piles up here); the run
// stops at the first frame that blew up (sim/scene/blow_up.h).
#include <functional>
#include <optional>
#include <vector>

#include "gl/read_package.h"
#include "sim/physics/accuracy.h"
#include "sim/scene/bind_groom.h"
#include "sim/scene/blow_up.h"
#include "sim/scene/lift_roots.h"
#include "sim/scene/scene.h"

namespace hairlod {

struct RunFrame {
  int index = 0;
  double t_s = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // head -> world
  std::vector<Eigen::Vector3f> positions;                  // every mass, world frame
  int scalp_contacts = 0, hair_pairs = 0;                  // found during the frame's substeps
  int hair_crossings = 0;                                  // segment pairs kept from passing through (hair_continuous)
  FrameAccuracy accuracy;                                  // at the frame's end (sim/physics/accuracy.h)
  bool render = false;                                     // one of the scene's render_frames
};

// The run's worst frame for each accuracy figure (every simulated frame
// measured, not only the kept ones), and the energy's drift.
struct RunAccuracy {
  double max_stretch = 0, p99_stretch = 0;  // the largest over the frames
  int max_beneath = 0;                      // the most masses beneath the surface at a frame's end
  long long frames_with_beneath = 0;
  long long entered_around = 0, entered_after_parent = 0, entered_through = 0;  // newly beneath (FrameAccuracy's), summed
  long long pairs_under_tolerance = 0;      // summed over the simulated frames' ends (not frame 0's)
  long long close_pairs_found = 0;          // by each frame's last substep, summed over the frames
  RootPairs root_pairs;                     // under the tolerance at every frame, in both sums: no response parts them
  long long hair_crossings = 0, strands_stopped = 0, hair_crossings_left = 0;  // hair_continuous: FrameStats', summed
  double energy_start_j = 0, energy_end_j = 0, energy_max_drift_j = 0;  // drift: |E - E(frame 0)|
};

struct RunTimings {
  double grow_s = 0, settle_s = 0;
  double simulate_s = 0;  // the frames' steps only (not the accuracy report, nor what `keep` does)
  double measure_s = 0;   // the accuracy report
  double max_frame_ms = 0;
  long long frames_on_all_threads = 0;  // the others ran on one (sim/scene/thread_choice.h)
};

struct RunSummary {
  int strands = 0, masses_per_strand = 0;
  int frames = 0;           // simulated (all of the scene's unless it blew up)
  RunTimings timings;
  RunAccuracy accuracy;
  std::optional<BlowUp> blow_up;  // where the run stopped, when a link went past kBlowUpStretch or not finite
  std::optional<BoundGroom> groom;  // the groom's binding (its state left empty); none for grown hair
  RootLift root_lift;               // grown strands moved out onto the collision surface
};

// The share of the close pairs found that were left under the tolerance (0 when none were found).
// without_root_pairs: the root pairs, in both sums at every simulated frame, taken out of both.
double pairs_left_share(const RunSummary& r, bool without_root_pairs);

// Frame 0 (the settled hair), every frames_every-th frame and every render
// frame, in order. The frame is reused: copy what must outlive the call.
using FrameSink = std::function<void(const RunFrame&)>;

// progress(frame, frames) after every frame.
RunSummary run_scene(const Scene& scene, const Package& package, const FrameSink& keep,
                     const std::function<void(int, int)>& progress = nullptr);

// Keeping every frame in memory, for tests and small studies.
std::vector<RunFrame> run_scene_frames(const Scene& scene, const Package& package, RunSummary* summary = nullptr);

}  // namespace hairlod
