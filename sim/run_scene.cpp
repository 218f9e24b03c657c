#include "sim/run_scene.h"

#include <chrono>
#include <cmath>
#include <set>

#include "sim/forces.h"
#include "sim/grow_skeletons.h"
#include "sim/hair_contact.h"
#include "sim/head_motion.h"
#include "sim/integrators.h"
#include "sim/scalp_contact.h"

namespace hairlod {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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
  p.scalp_friction_n_s_per_m = sc.forces.scalp_friction;
  p.scalp_absorption_n_s_per_m = sc.forces.scalp_absorption;
  p.scalp_repulsion_n_s_per_m = sc.forces.scalp_repulsion;
  p.coulomb_mu = sc.forces.coulomb_mu;
  return p;
}

}  // namespace

RunResult run_scene(const Scene& sc, const std::function<void(int, int)>& progress) {
  RunResult out;
  auto t0 = Clock::now();
  out.package = read_package(sc.package);
  out.timings.open_s = since(t0);

  t0 = Clock::now();
  GrowParams g;
  g.strands = sc.hair.strands, g.masses = sc.hair.masses, g.length_m = sc.hair.length_m;
  g.strand_mass_kg = sc.hair.strand_mass_kg, g.seed = uint32_t(sc.hair.seed);
  g.skeletons_per_root = sc.hair.representation == Representation::clusters ? 3 : 1;
  g.drape_centre = drape_centre(out.package.scalp);
  HairState s = grow_skeletons(out.package.roots, g);
  out.strands = s.strands(), out.masses_per_strand = s.masses_per_strand;
  const HairPhysics physics = physics_of(sc);
  const ShellParams shell{sc.collision.shell_thickness_m, 0.0001};
  const TriMesh& surface = sc.collision.surface == CollisionSurface::head ? out.package.head : out.package.scalp;
  const ScalpContact scalp(surface, sc.collision.scalp, shell);
  out.timings.grow_s = since(t0);

  // Settle on the still head at its starting pose.
  t0 = Clock::now();
  const Eigen::Isometry3d start = world_from_head(sc.motion, 0);
  for (auto& x : s.x) x = start * x;
  {
    const ScalpContact settle_scalp(surface,
                                    sc.collision.scalp == ScalpMethod::none ? ScalpMethod::swept : sc.collision.scalp, shell);
    HairPhysics damped = physics;
    damped.air_friction_n_s_per_m = std::max(physics.air_friction_n_s_per_m, 2e-4);
    StepInputs in;
    in.physics = &damped, in.scalp = &settle_scalp, in.pose0 = in.pose1 = start, in.dt = 1.0 / 120;
    in.threads = scene_threads(sc);
    StepScratch w;
    for (int k = 0; k < 120; ++k) step(Integrator::ftl, s, in, w);
    for (auto& v : s.v) v.setZero();
  }
  out.timings.settle_s = since(t0);

  t0 = Clock::now();
  const int frames = std::max(1, int(std::lround(sc.time.duration_s / sc.time.frame_s)));
  out.frames = frames;
  const std::set<int> renders(sc.outputs.render_frames.begin(), sc.outputs.render_frames.end());
  const std::optional<BroadPhase> hair = broad_phase(sc.collision.hair);
  StepInputs in;
  in.physics = &physics;
  in.scalp = sc.collision.scalp == ScalpMethod::none ? nullptr : &scalp;
  in.response = sc.forces.contact;
  in.dt = sc.time.frame_s / sc.time.substeps;
  in.threads = scene_threads(sc);
  StepScratch w;
  auto keep = [&](int index, double t, const Eigen::Isometry3d& pose, int contacts, int pairs) {
    RunFrame f{index, t, pose, {}, contacts, pairs};
    f.positions.reserve(s.x.size());
    for (const auto& x : s.x) f.positions.push_back(x.cast<float>());
    out.kept.push_back(std::move(f));
  };
  keep(0, 0, start, 0, 0);
  double t = 0;
  for (int frame = 1; frame <= frames; ++frame) {
    const auto frame_start = Clock::now();
    int contacts = 0, pairs = 0;
    for (int k = 0; k < sc.time.substeps; ++k) {
      in.pose0 = world_from_head(sc.motion, t);
      in.pose1 = world_from_head(sc.motion, t + in.dt);
      // Hair-hair first, so the step's own constraints (follow-the-leader's
      // lengths) have the last word, as the paper's response changes the net
      // force before it integrates.
      if (hair) pairs += resolve_hair_contacts(s, in, *hair, sc.collision.hair_tolerance_m);
      contacts += step(sc.integrator, s, in, w).scalp_contacts;
      t += in.dt;
    }
    out.timings.max_frame_ms = std::max(out.timings.max_frame_ms, 1e3 * since(frame_start));
    out.max_stretch = std::max(out.max_stretch, max_stretch(s));
    for (const auto& x : s.x) out.finite = out.finite && x.allFinite();
    if (frame % sc.outputs.frames_every == 0 || renders.count(frame))
      keep(frame, t, world_from_head(sc.motion, t), contacts, pairs);
    if (progress) progress(frame, frames);
  }
  out.timings.simulate_s = since(t0);
  return out;
}

}  // namespace hairlod
