#pragma once
// A full head on a CPU, and every strand simulated (issue 18), per frame,
// beside the machine's memory bandwidth measured in the same run. The hair:
// follow-the-leader at `substeps` a frame (1, as Table 1's), the projection
// response against the package's scalp (as Table 1: the paper's collider),
// the head turning 25 deg at 0.5 Hz, on every core (each frame on all
// threads or on one, as measured: sim/scene/thread_choice.h), under each of
// `colliders`:
//   swept     the continuous test of every mass's move (swept_point_scalp.h),
//             the simulator's default
//   sdf_grid  the sampled signed distance (sdf_grid.h, 1 mm cells), one
//             lookup a mass: approximate, and discrete
// Times are medians and maxima over the measured frames, after the hair has
// grown and settled (sim/scene/scene_sim.h). Accuracy at the last frame, not
// timed: the masses beneath the scalp (the exact parity test of
// sim/physics/accuracy.h) and the largest stretch.
//   guides        `guides` x `masses` simulated, and `render_strands` x
//                 `render_points` interpolated from them straight into a GL
//                 LINES vertex buffer (float32 position and tangent,
//                 interpolate_strand_lines), double buffered: frame f writes
//                 buffer f % 2 in place while a renderer would draw the other
//   every strand  as many skeletons simulated as strands drawn
// The full head is guides at the counts, also on one thread (the
// baseline of the threads) and beside `contend` busy processes; the sweep
// runs both ways at each strand count, the guides then count /
// strands_per_guide.
#include <functional>
#include <string>
#include <vector>

#include "core/memory_bandwidth.h"
#include "gl/read_package.h"
#include "sim/scene/scene.h"
#include "sim/studies/frame_times.h"

namespace hairlod {

struct ScaleParams {
  int guides = 5000, masses = 32, render_strands = 150000, render_points = 32;
  int substeps = 1;              // a frame of 1/30 s
  int frames = 30;               // measured, for guides
  int every_strand_frames = 10;  // measured, for every strand simulated
  std::vector<int> counts = {1000, 3000, 10000, 30000, 75000, 150000};
  int strands_per_guide = 30;    // the sweep's guides: count / this (150 000 / 5 000 as the full head)
  int threads = 0;               // 0: every core
  int contend = 0;               // > 0: the full head timed again beside this many busy processes
  std::vector<ScalpCollision> colliders = {ScalpCollision::swept, ScalpCollision::sdf_grid};
};

struct ScaleRun {
  int strands_simulated = 0, masses = 0, render_strands = 0, render_points = 0;  // render_strands 0: every strand
  int frames = 0;
  double grow_and_settle_s = 0, ties_ms = 0;
  FrameTimes simulate, interpolate, total;  // interpolate: into the vertex buffer, tangents included
  double scalp_contacts_per_frame = 0;
  int beneath_at_end = 0;         // non-root masses beneath the scalp at the last frame
  double max_stretch_at_end = 0;  // |segment| / rest - 1, the largest at the last frame
  long long frames_on_all_threads = 0;
  size_t vertex_buffer_bytes = 0;  // each of the two
  // Counted, not measured (no hardware counters here): the follow-the-leader
  // state (x, v, forces, previous and predicted positions, 5 x 24 bytes a
  // mass) read and written once a substep, plus the vertex buffer written once.
  double counted_traffic_bytes = 0;
};

struct ScaleColliderRuns {
  ScalpCollision collider = ScalpCollision::swept;
  ScaleRun full_head, full_head_1_thread, full_head_contended;  // the last frames 0 unless ScaleParams::contend
  std::vector<ScaleRun> guides_sweep, every_strand;
};

struct ScaleResult {
  std::vector<ScaleColliderRuns> colliders;
  MemoryBandwidth bandwidth, bandwidth_1_thread;
  int threads = 1;
};

using ScaleProgress = std::function<void(const std::string&)>;
ScaleResult run_scale(const Package& package, const std::string& package_dir, const ScaleParams& params,
                      const ScaleProgress& progress);

}  // namespace hairlod
