#pragma once
// A peer (issue 18): Bullet's soft-body ropes (btSoftBody, Debian's
// libbullet 3.24, single precision) on Table 1's scene, beside ours in one
// run. 100 strands x 80 masses on the package's roots, grown and settled by
// ours (sim/scene/scene_sim.h) and handed to both as the same start; then
// `frames` of Table 1's gentle shake (table1_motion()), the package's scalp
// mesh the collider of both (Table 1's, the paper's):
//   ours    follow-the-leader, the swept test with the projection response
//   bullet  one btSoftBody rope a strand (links at the rest length, the root
//           anchored to the head, a kinematic body), `bullet_iterations`
//           position iterations a substep; the scalp a compound of convex
//           prisms, one a triangle (the triangle and its copy
//           `prism_depth_m` inward): Bullet's soft bodies meet convex shapes
//           only (its sparse SDF gives 0 for a concave mesh)
// Per run: ms a frame (median), masses beneath the scalp (the exact parity
// test of sim/physics/accuracy.h, the most at any frame's end), largest
// stretch. Stability: each at dt = frame / substeps for every entry of
// `substep_ladder`; stable when every position stays finite, within 1 m of
// the head, and the stretch under 10 %.
#include <functional>
#include <string>
#include <vector>

#include "gl/read_package.h"

namespace hairlod {

struct BulletParams {
  int strands = 100, masses = 80;
  double length_m = 0.25, strand_mass_kg = 0.001, stiffness_n_per_m = 500, coulomb_mu = 0.3;
  int frames = 30;
  int ours_substeps = 1;
  int bullet_substeps = 64, bullet_iterations = 10;
  double prism_depth_m = 0.03, margin_m = 0.0005, voxel_m = 0.002;
  std::vector<int> substep_ladder = {1, 4, 16, 64};
  int threads = 0;  // ours (Bullet's soft bodies step on one)
};

struct PeerRun {
  std::string method;  // "ours" or "bullet"
  int substeps = 0, iterations = 0, frames = 0;
  double ms_per_frame = 0, max_frame_ms = 0;
  int most_beneath = 0;          // masses beneath the scalp at a frame's end, the most over the frames
  long long frames_with_beneath = 0;
  long long entered_around = 0, entered_after_parent = 0, entered_through = 0;  // newly beneath (FrameAccuracy's)
  double max_stretch = 0;       // over every segment and frame
  bool stable = false;          // finite, within 1 m of the head, stretch under 10 %
};

struct BulletResult {
  PeerRun ours, bullet;                 // at ours_substeps and bullet_substeps
  std::vector<PeerRun> ours_ladder, bullet_ladder;
  int collider_triangles = 0;
  int bullet_version = 0;  // btGetVersion(): 324 is 3.24
  double ours_largest_stable_dt_s = 0, bullet_largest_stable_dt_s = 0;  // 0: none on the ladder
};

using BulletProgress = std::function<void(const std::string&)>;
BulletResult run_bullet_peer(const Package& package, const std::string& package_dir, const BulletParams& params,
                             const BulletProgress& progress);

}  // namespace hairlod
