#pragma once
// A scene's hair, ready to step frame by frame under any head motion: the
// package opened, one base skeleton per chosen root grown and settled on
// the still head at `start` (1 s of follow-the-leader with the scene's
// scalp collision, swept when it has none, so every integrator starts from
// the same resting hair). Each frame then runs the scene's integrator,
// forces and collisions over its substeps while the head moves from one
// pose to the next. run_scene drives it with the scene's motion; the
// viewer with the mouse.
#include <functional>
#include <memory>
#include <optional>

#include "gl/read_package.h"
#include "sim/physics/hair_state.h"
#include "sim/scene/scene.h"

namespace hairlod {

class ScalpContact;

struct FrameStats {
  int scalp_contacts = 0, hair_pairs = 0;
};

class SceneSim {
 public:
  SceneSim(const Scene& scene, const Eigen::Isometry3d& start);
  ~SceneSim();
  SceneSim(const SceneSim&) = delete;
  SceneSim& operator=(const SceneSim&) = delete;

  // One frame of scene.time.frame_s: pose(t) for t in [t, t + frame_s] is
  // the head's pose. t is advanced by the substeps' dt, one by one.
  FrameStats advance(double& t, const std::function<Eigen::Isometry3d(double)>& pose);

  const HairState& state() const { return s_; }
  const Package& package() const { return package_; }
  int skeletons_per_segment() const;
  double open_s = 0, grow_s = 0, settle_s = 0;  // measured in the constructor

 private:
  Scene scene_;
  Package package_;
  HairState s_;
  HairPhysics physics_;
  std::unique_ptr<ScalpContact> scalp_;
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace hairlod
