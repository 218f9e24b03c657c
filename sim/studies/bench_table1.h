#pragma once
// The paper's Table 1 (frame process time) reproduced: 1 and 100 strands, 1
// and 100 clusters (a cluster is its three skeletons), 80 masses each, with
// no collision, scalp collision (SC), hair-hair collision (HC) and both, on
// a scalp of about 104 triangles as in the paper; the paper's algorithms and
// ours side by side in one run. A frame is 1/30 s of simulated time, every
// substep and collision included, the head shaking gently (20 deg at 1 Hz).
//   paper  the paper's integrator at paper_substeps per frame (its explicit
//          springs need dt < sqrt(m/k)), SC by the paper's exhaustive
//          shell test with its response every substep, HC by its exhaustive
//          O(N^3) test with its response once per frame ("in each frame")
//   fast   follow-the-leader at fast_substeps per frame, SC by the swept
//          (continuous) test with the projection response, HC by the
//          uniform grid with projection, every substep
//   fast_continuous  (HC rows) fast with collision.hair_continuous: no strand
//          passes through another during a substep (hair_crossings.h)
#include <functional>
#include <string>
#include <vector>

#include "collision/point_scalp.h"
#include "gl/read_package.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/scene/scene.h"
#include "sim/physics/hair_state.h"

namespace hairlod {

struct Table1Params {
  int frames = 30;              // measured per row (after none warm-up)
  int paper_frames = 6;         // the paper's rows are slow
  double frame_s = 1.0 / 30;
  // The paper's explicit springs: an 80-mass chain's fastest mode is
  // 2 sqrt(k/m), so dt must stay under sqrt(m/k) (1.6e-4 s for the
  // defaults); 0 picks the substeps for dt = 0.8 sqrt(m/k).
  int paper_substeps = 0;
  int fast_substeps = 1;
  int threads = 0;              // ours: strands in parallel (0: every core); also timed on one thread
  int contend = 0;              // > 0: ours timed once more with this many busy processes beside it
  GrowParams grow;              // strands and skeletons_per_root set per row
  HairPhysics physics;
  double hair_tolerance_m = 0.002;
  ShellParams shell;
};

struct Table1Row {
  std::string workload;    // "1 strand", "100 strands", "1 cluster", "100 clusters"
  std::string collisions;  // "none", "SC", "HC", "SC+HC"
  std::string method;      // "paper", "fast" or "fast_continuous"
  double ms_per_frame = 0; // median over the measured frames, on `threads`
  double ms_per_frame_1_thread = 0;  // the same run on one thread, frame for frame in turn with it
  double ms_contended = -1, ms_contended_1_thread = -1;  // both again beside `contend` busy processes (-1: not run)
  int frames = 0, substeps = 0, skeletons = 0, threads = 1;
  double scalp_contacts_per_frame = 0, hair_pairs_per_frame = 0;
  double hair_crossings_per_frame = 0;  // fast_continuous: segment pairs kept from passing through
  double paper_reported_s = -1;  // Table 1's figure, -1 for n/a
  bool paper_reported_more_than = false;  // the paper wrote "> x"
};

int table1_threads(const Table1Params& params);  // threads resolved
MotionSpec table1_motion();                       // the head's gentle shake: 20 deg at 1 Hz

using Table1Progress = std::function<void(const std::string&)>;
std::vector<Table1Row> run_table1(const Package& package, const Table1Params& params, const Table1Progress& progress);

}  // namespace hairlod
