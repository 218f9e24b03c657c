#include "sim/studies/bench_scale.h"

#include <algorithm>
#include <array>
#include <memory>

#include "core/busy_processes.h"
#include "core/error.h"
#include "core/machine.h"
#include "core/stopwatch.h"
#include "sim/lod/guide_interpolation.h"
#include "sim/physics/accuracy.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/scene/head_motion.h"
#include "sim/scene/scene_sim.h"

namespace hairlod {
namespace {

using Clock = SteadyClock;

Scene scale_scene(const std::string& package_dir, const ScaleParams& p, ScalpCollision collider, int strands, int frames) {
  Scene s;
  s.package = package_dir;
  s.hair.strands = strands, s.hair.masses = p.masses, s.hair.length_m = 0.3, s.hair.strand_mass_kg = 0.001;
  s.physics.stiffness_n_per_m = 500, s.physics.coulomb_mu = 0.3;
  s.motion.preset = MotionPreset::turn, s.motion.amplitude_deg = 25, s.motion.frequency_hz = 0.5;
  s.time.frame_s = 1.0 / 30, s.time.substeps = p.substeps, s.time.duration_s = frames / 30.0;
  s.integrator = Integrator::ftl;
  s.contact = ContactModel::projection;
  s.collision.scalp = collider, s.collision.surface = CollisionSurface::scalp;
  s.threads = p.threads;
  return s;
}

// `strands` skeletons simulated over `frames`; with render_strands > 0, that
// many strands interpolated from them every frame into two vertex buffers in turn.
ScaleRun run_one(const Package& package, const std::string& dir, const ScaleParams& p, ScalpCollision collider,
                 int strands, int render_strands, int frames) {
  const int masses = p.masses, render_points = p.render_points;
  const Scene scene = scale_scene(dir, p, collider, strands, frames);
  const auto motion = [&](double t) { return world_from_head(scene.motion, t); };
  ScaleRun r;
  r.strands_simulated = strands, r.masses = masses, r.render_strands = render_strands, r.render_points = render_points;
  r.frames = frames;
  auto t0 = Clock::now();
  SceneSim sim(scene, package, motion);
  r.grow_and_settle_s = seconds_since(t0);

  GuideTies ties;
  std::array<std::vector<float>, 2> buffers;
  if (render_strands > 0) {
    const std::vector<Eigen::Vector3f> render_roots =
        seeded_render_roots(package.roots.position, render_strands, scene.hair.seed + 1);  // as hairsim guides
    std::vector<Eigen::Vector3f> guide_roots;
    for (const auto& g : sim.state().root_head) guide_roots.push_back(g.cast<float>());
    t0 = Clock::now();
    ties = tie_to_guides(guide_roots, masses, render_roots, render_points);
    r.ties_ms = ms_since(t0);
    for (auto& b : buffers) b.assign(size_t(render_strands) * size_t(render_points) * 6, 0.f);
    r.vertex_buffer_bytes = buffers[0].size() * sizeof(float);
  }
  std::vector<double> sim_ms, interp_ms, total_ms;
  std::vector<Eigen::Vector3f> guides;
  long long contacts = 0;
  for (int f = 0; f < frames; ++f) {
    t0 = Clock::now();
    contacts += sim.advance().scalp_contacts;
    r.frames_on_all_threads += sim.last_frame_threads() > 1;
    sim_ms.push_back(ms_since(t0));
    if (render_strands > 0) {
      const auto t1 = Clock::now();
      positions_as_float(sim.state(), guides);
      interpolate_strand_lines(ties, guides, motion(sim.t_s()).cast<float>(), buffers[size_t(f % 2)].data(),
                               sim.last_frame_threads());
      interp_ms.push_back(ms_since(t1));
    }
    total_ms.push_back(ms_since(t0));
  }
  r.simulate = frame_times(sim_ms), r.interpolate = frame_times(interp_ms), r.total = frame_times(total_ms);
  const AccuracyProbe probe(package.scalp, drape_centre(package.scalp), 0.0);
  const FrameAccuracy end = probe.measure(sim.state(), motion(sim.t_s()), scene.physics, scene_threads(scene));
  r.beneath_at_end = end.beneath, r.max_stretch_at_end = end.max_stretch;
  r.scalp_contacts_per_frame = double(contacts) / frames;
  const double masses_simulated = double(strands) * masses;
  r.counted_traffic_bytes = masses_simulated * 5 * 24 * 2 * scene.time.substeps + double(r.vertex_buffer_bytes);
  return r;
}

}  // namespace

ScaleResult run_scale(const Package& package, const std::string& dir, const ScaleParams& p,
                      const ScaleProgress& progress) {
  int most = std::max(p.guides, p.render_strands);
  for (const int n : p.counts) most = std::max(most, n);
  if (size_t(most) > package.roots.size())
    throw Error("bench scale: the package has " + std::to_string(package.roots.size()) + " roots, fewer than the " +
                std::to_string(most) + " strands asked (preprocess with --roots " + std::to_string(most) + ")");
  ScaleResult out;
  out.threads = resolve_threads(p.threads);
  progress("memory bandwidth (STREAM copy and triad, 3 x 256 MiB)");
  out.bandwidth = measure_memory_bandwidth(out.threads);
  out.bandwidth_1_thread = measure_memory_bandwidth(1);
  const auto say = [&](const char* what, const ScaleRun& r) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "%s: %d x %d simulated%s: simulate %.1f ms, interpolate %.1f ms, frame %.1f ms (median; max %.1f) "
                  "over %d frames, grown and settled in %.1f s; at the end %d masses beneath the scalp, stretch %.2g",
                  what, r.strands_simulated, r.masses,
                  r.render_strands ? (", " + std::to_string(r.render_strands) + " x " + std::to_string(r.render_points) + " drawn").c_str() : "",
                  r.simulate.median_ms, r.interpolate.median_ms, r.total.median_ms, r.total.max_ms, r.frames,
                  r.grow_and_settle_s, r.beneath_at_end, r.max_stretch_at_end);
    progress(line);
  };
  for (const ScalpCollision c : p.colliders) {
    ScaleColliderRuns& runs = out.colliders.emplace_back();
    runs.collider = c;
    const std::string name(scalp_collision_name(c));
    progress(name + ": full head, " + std::to_string(p.guides) + " guides, " + std::to_string(p.render_strands) +
             " strands drawn");
    runs.full_head = run_one(package, dir, p, c, p.guides, p.render_strands, p.frames);
    say((name + ": full head").c_str(), runs.full_head);
    ScaleParams one = p;
    one.threads = 1;
    runs.full_head_1_thread = run_one(package, dir, one, c, p.guides, p.render_strands, p.frames);
    say((name + ": full head on one thread").c_str(), runs.full_head_1_thread);
    if (p.contend > 0) {
      const BusyProcesses busy(p.contend);
      runs.full_head_contended = run_one(package, dir, p, c, p.guides, p.render_strands, p.frames);
      say((name + ": full head beside " + std::to_string(p.contend) + " busy").c_str(), runs.full_head_contended);
    }
    for (const int n : p.counts) {
      runs.guides_sweep.push_back(run_one(package, dir, p, c, std::max(1, n / p.strands_per_guide), n, p.frames));
      say((name + ": guides").c_str(), runs.guides_sweep.back());
    }
    for (const int n : p.counts) {
      runs.every_strand.push_back(run_one(package, dir, p, c, n, 0, p.every_strand_frames));
      say((name + ": every strand").c_str(), runs.every_strand.back());
    }
  }
  return out;
}

}  // namespace hairlod
