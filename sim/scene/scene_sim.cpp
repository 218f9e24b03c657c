#include "sim/scene/scene_sim.h"


#include "core/stopwatch.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/physics/hair_contact.h"
#include "sim/physics/integrators.h"
#include "sim/physics/scalp_contact.h"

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

// Physics of a scene (forces, hair) as the integrators take it.
HairPhysics physics_of(const Scene& sc) {
  HairPhysics p;
  p.gravity_mps2 = sc.forces.gravity_mps2;
  p.stiffness_n_per_m = sc.hair.stiffness_n_per_m;
  p.spring_damping_n_s_per_m = sc.hair.spring_damping_n_s_per_m;
  p.bending_n_per_m = sc.hair.bending_n_per_m;
  p.air_friction_n_s_per_m = sc.forces.air_friction_n_s_per_m;
  p.wind_mps = sc.wind.velocity_mps;
  p.scalp_friction_n_s_per_m = sc.forces.scalp_friction_n_s_per_m;
  p.scalp_absorption_n_s_per_m = sc.forces.scalp_absorption_n_s_per_m;
  p.scalp_repulsion_n_s_per_m = sc.forces.scalp_repulsion_n_s_per_m;
  p.coulomb_mu = sc.forces.coulomb_mu;
  return p;
}

}  // namespace

struct SceneSim::Scratch {
  StepInputs in;
  StepScratch w;
};

int SceneSim::skeletons_per_segment() const { return scene_.hair.representation == Representation::clusters ? 3 : 1; }

SceneSim::SceneSim(const Scene& sc, const Eigen::Isometry3d& start) : scene_(sc), scratch_(std::make_unique<Scratch>()) {
  auto t0 = Clock::now();
  package_ = read_package(sc.package);
  open_s = seconds_since(t0);

  t0 = Clock::now();
  GrowParams g;
  g.strands = sc.hair.strands, g.masses = sc.hair.masses, g.length_m = sc.hair.length_m;
  g.strand_mass_kg = sc.hair.strand_mass_kg, g.seed = sc.hair.seed;
  g.skeletons_per_root = skeletons_per_segment();
  g.drape_centre = drape_centre(package_.scalp);
  s_ = grow_skeletons(package_.roots, g);
  physics_ = physics_of(sc);
  const ShellParams shell{sc.collision.shell_thickness_m, 0.0001};
  const TriMesh& surface = sc.collision.surface == CollisionSurface::head ? package_.head : package_.scalp;
  scalp_ = std::make_unique<ScalpContact>(surface, sc.collision.scalp, shell);
  grow_s = seconds_since(t0);

  // Settle on the still head at its starting pose.
  t0 = Clock::now();
  for (auto& x : s_.x) x = start * x;
  {
    const ScalpContact settle_scalp(surface,
                                    sc.collision.scalp == ScalpMethod::none ? ScalpMethod::swept : sc.collision.scalp, shell);
    HairPhysics damped = physics_;
    damped.air_friction_n_s_per_m = std::max(physics_.air_friction_n_s_per_m, 2e-4);
    StepInputs in;
    in.physics = &damped, in.scalp = &settle_scalp, in.pose0 = in.pose1 = start, in.dt = 1.0 / 120;
    in.threads = scene_threads(sc);
    StepScratch w;
    for (int k = 0; k < 120; ++k) step(Integrator::ftl, s_, in, w);
    for (auto& v : s_.v) v.setZero();
  }
  settle_s = seconds_since(t0);

  StepInputs& in = scratch_->in;
  in.physics = &physics_;
  in.scalp = sc.collision.scalp == ScalpMethod::none ? nullptr : scalp_.get();
  in.response = sc.forces.contact;
  in.dt = sc.time.frame_s / sc.time.substeps;
  in.threads = scene_threads(sc);
}

SceneSim::~SceneSim() = default;

FrameStats SceneSim::advance(double& t, const std::function<Eigen::Isometry3d(double)>& pose) {
  StepInputs& in = scratch_->in;
  const std::optional<BroadPhase> hair = broad_phase(scene_.collision.hair);
  FrameStats out;
  for (int k = 0; k < scene_.time.substeps; ++k) {
    in.pose0 = pose(t);
    in.pose1 = pose(t + in.dt);
    // Hair-hair first, so the step's own constraints (follow-the-leader's
    // lengths) have the last word, as the paper's response changes the net
    // force before it integrates.
    if (hair) out.hair_pairs += resolve_hair_contacts(s_, in, *hair, scene_.collision.hair_tolerance_m);
    out.scalp_contacts += step(scene_.integrator, s_, in, scratch_->w).scalp_contacts;
    t += in.dt;
  }
  return out;
}

}  // namespace hairlod
