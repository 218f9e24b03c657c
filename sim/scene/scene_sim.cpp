#include "sim/scene/scene_sim.h"

#include <algorithm>

#include "core/error.h"
#include "core/stopwatch.h"
#include "io/read_groom.h"
#include "sim/physics/contact_passes.h"
#include "sim/physics/scalp_contact.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/scene/lift_roots.h"

namespace hairlod {
namespace {

using Clock = SteadyClock;

std::optional<BroadPhase> broad_phase(HairCollision h) {
  switch (h) {
    case HairCollision::none: return std::nullopt;
    case HairCollision::paper_exhaustive: return BroadPhase::exhaustive;
    case HairCollision::paper_strand_boxes: return BroadPhase::strand_boxes;
    case HairCollision::uniform_grid: return BroadPhase::uniform_grid;
  }
  return std::nullopt;
}

// The scene's contact rounds, the same for the settle and the run.
ContactRounds contact_rounds(const CollisionSpec& c) {
  return {c.contact_passes, c.contact_sweep, c.contact_refind};
}

// The groom bound to the package: in its head's frame and unit (or the scene's unit).
std::unique_ptr<BoundGroom> bind_scene_groom(const Scene& sc, const Package& package) {
  if (sc.representation != Representation::strands)
    throw Error(sc.groom.file.string() + ": a groom is simulated as strands (one skeleton per strand); set "
                "\"representation\": \"strands\"");
  GroomBinding b;
  b.head_from_file = head_from_file_of_package(sc.package, sc.groom.units);
  b.masses = sc.hair.masses;
  b.strand_mass_kg = sc.hair.strand_mass_kg;
  b.on_scalp_m = sc.groom.on_scalp_m, b.on_head_m = sc.groom.on_head_m;
  b.drop_off_scalp = sc.groom.drop_off_scalp;
  b.threads = scene_threads(sc);
  return std::make_unique<BoundGroom>(bind_groom(read_groom(sc.groom.file), package, b));
}

}  // namespace

SceneSim::SceneSim(const Scene& sc, const Package& package, PoseAt pose) : physics_(sc.physics) {
  auto t0 = Clock::now();
  GrowLayout layout;
  layout.skeletons_per_root = skeletons_per_segment(sc);
  layout.drape_centre = drape_centre(package.scalp);
  layout.whorl = crown_whorl(package.roots, layout.drape_centre);
  if (!sc.groom.file.empty()) {
    groom_ = bind_scene_groom(sc, package);
    s_ = groom_->state;
  } else {
    s_ = grow_skeletons(package.roots, sc.hair, layout);
  }
  const bool styled = groom_ || sc.hair.style == HairStyle::combed;
  if (styled && sc.integrator != Integrator::ftl)
    throw Error(sc.package.string() + ": combed hair and grooms hold their shape with the ftl integrator only; set "
                "\"integrator\": \"ftl\"");
  const TriMesh& surface = sc.collision.surface == CollisionSurface::head ? package.head : package.scalp;
  scalp_ = std::make_unique<ScalpContact>(surface, sc.collision.scalp, sc.shell);
  grow_s = seconds_since(t0);

  t0 = Clock::now();
  // The start's collider: the scene's, swept when it has none.
  const ScalpContact start_scalp(surface, sc.collision.scalp == ScalpMethod::none ? ScalpMethod::swept : sc.collision.scalp,
                                 sc.shell);
  if (!groom_) root_lift = lift_roots_onto(start_scalp, s_);
  const Eigen::Isometry3d start = pose(0);
  for (auto& x : s_.x) x = start * x;
  if (styled) {
    // Outside the collider at rest length from the roots, then the rest shape taken there.
    StepInputs in;
    in.scalp = &start_scalp, in.pose0 = in.pose1 = start, in.threads = scene_threads(sc);
    restore_lengths_outside(s_, in);
    set_rest_shape(s_, physics_, start, sc.hair.rest_shape);
  } else {  // settle on the still head at its starting pose
    HairPhysics damped = physics_;
    damped.air_friction_n_s_per_m = std::max(physics_.air_friction_n_s_per_m, 2e-4);
    StepperSetup settle;
    settle.in.physics = &damped, settle.in.scalp = &start_scalp, settle.in.dt = 1.0 / 120;
    // The settle is ftl's whatever the scene's integrator: its bending kept within ftl's explicit
    // limit at the settle's step (integrators.h), so only the run itself can be refused for it.
    damped.bending_n_per_m = std::min(damped.bending_n_per_m, ftl_bending_limit_n_per_m(s_.mass_kg, settle.in.dt));
    settle.in.threads = scene_threads(sc);
    settle.in.keep_lengths = sc.collision.keep_lengths;
    settle.in.pose0 = settle.in.pose1 = start;
    // The drape knows the scalp only: a strand hanging past an ear or the jaw can start inside the
    // head, where a swept test never finds it. One sweep from the roots puts every mass outside, at
    // rest length from its parent (not for the scene before issue 19, keep_lengths false).
    if (sc.collision.keep_lengths) restore_lengths_outside(s_, settle.in);
    settle.substeps = 120;
    // With contact passes the hair starts apart too (the run's pairs resolved at every settling step).
    if (sc.collision.contact_passes > 0) {
      settle.hair = broad_phase(sc.collision.hair);
      settle.hair_tolerance_m = sc.collision.hair_tolerance_m;
      settle.contact = contact_rounds(sc.collision);
      settle.hair_support = sc.collision.hair_support;
    }
    Stepper(settle, [start](double) { return start; }).frame(s_);
    for (auto& v : s_.v) v.setZero();
  }  // not styled
  settle_s = seconds_since(t0);

  StepperSetup run;
  run.integrator = sc.integrator;
  run.in.physics = &physics_;
  run.in.scalp = sc.collision.scalp == ScalpMethod::none ? nullptr : scalp_.get();
  run.in.response = sc.contact;
  run.in.dt = sc.time.frame_s / sc.time.substeps;
  run.in.threads = scene_threads(sc);
  run.substeps = sc.time.substeps;
  run.hair = broad_phase(sc.collision.hair);
  run.hair_tolerance_m = sc.collision.hair_tolerance_m;
  run.in.keep_lengths = sc.collision.keep_lengths;
  run.contact = contact_rounds(sc.collision);
  run.hair_support = sc.collision.hair_support;
  run.hair_continuous = sc.collision.hair_continuous;
  stepper_ = std::make_unique<Stepper>(run, std::move(pose));
}

SceneSim::~SceneSim() = default;

}  // namespace hairlod
