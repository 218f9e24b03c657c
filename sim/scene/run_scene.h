#pragma once
// A scene run: the package opened, one base skeleton per chosen root grown
// and settled on the still head (1 s of follow-the-leader with the scene's
// scalp collision, swept when it has none, so every integrator starts from
// the same resting hair), then the scene's motion, integrator, forces and
// collisions frame after frame. Plain structs out; no files written here.
#include <functional>
#include <vector>

#include "gl/read_package.h"
#include "sim/physics/hair_state.h"
#include "sim/scene/scene.h"

namespace hairlod {

struct RunFrame {
  int index = 0;
  double t_s = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // head -> world
  std::vector<Eigen::Vector3f> positions;                  // every mass, world frame
  int scalp_contacts = 0, hair_pairs = 0;
};

struct RunTimings {
  double open_s = 0, grow_s = 0, settle_s = 0, simulate_s = 0;
  double max_frame_ms = 0;
};

struct RunResult {
  Package package;
  int strands = 0, masses_per_strand = 0, frames = 0;
  std::vector<RunFrame> kept;  // every frames_every-th frame and every render frame
  RunTimings timings;
  double max_stretch = 0;      // over the run
  bool finite = true;
};

// progress(frame, frames) after every frame.
RunResult run_scene(const Scene& scene, const std::function<void(int, int)>& progress);

}  // namespace hairlod
