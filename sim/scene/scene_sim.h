#pragma once
// A scene's hair, ready to step frame by frame under any head motion: one
// base skeleton per chosen root of the package, grown and settled on the
// still head at pose(0) (1 s of follow-the-leader with the scene's scalp
// collision, swept when it has none, so every integrator starts from the
// same resting hair). Combed hair (hair.style) and a groom (groom.file,
// bound by bind_groom.h) are not settled: they are put outside the collider
// at rest length, and their rest shape (sim/physics/rest_shape.h) is taken
// there, sag-free by default, so they start as styled. Each frame then runs
// the scene's integrator, forces and collisions over its substeps
// (sim/scene/stepper.h) while the head follows pose: the scene's motion in a
// run, the mouse in the viewer.
#include <memory>

#include "gl/read_package.h"
#include "sim/scene/bind_groom.h"
#include "sim/scene/lift_roots.h"
#include "sim/physics/hair_state.h"
#include "sim/scene/scene.h"
#include "sim/scene/stepper.h"

namespace hairlod {

class ScalpContact;

class SceneSim {
 public:
  // The package must outlive the SceneSim (its collision surface is read in place).
  SceneSim(const Scene& scene, const Package& package, PoseAt pose);
  ~SceneSim();
  SceneSim(const SceneSim&) = delete;
  SceneSim& operator=(const SceneSim&) = delete;

  // One frame of scene.time.frame_s.
  FrameStats advance() { return stepper_->frame(s_); }
  int last_frame_threads() const { return stepper_->last_frame_threads(); }
  double t_s() const { return stepper_->t_s(); }

  const HairState& state() const { return s_; }
  // The groom's binding (counts and where each root went); null for grown hair.
  const BoundGroom* groom() const { return groom_.get(); }
  double grow_s = 0, settle_s = 0;  // measured in the constructor
  RootLift root_lift;               // grown strands moved out onto the collision surface (lift_roots.h)

 private:
  HairState s_;
  std::unique_ptr<BoundGroom> groom_;
  HairPhysics physics_;
  std::unique_ptr<ScalpContact> scalp_;
  std::unique_ptr<Stepper> stepper_;
};

}  // namespace hairlod
