#include "sim/scene/run_scene.h"

#include <set>

#include "core/interrupt.h"
#include "core/stopwatch.h"
#include "sim/scene/blow_up.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/scene/head_motion.h"
#include "sim/scene/scene_sim.h"

namespace hairlod {

using Clock = SteadyClock;

RunSummary run_scene(const Scene& sc, const Package& package, const FrameSink& keep,
                     const std::function<void(int, int)>& progress) {
  RunSummary out;
  const auto motion = [&sc](double t) { return world_from_head(sc.motion, t); };
  SceneSim sim(sc, package, motion);
  out.timings.grow_s = sim.grow_s, out.timings.settle_s = sim.settle_s;
  out.root_lift = sim.root_lift;
  const HairState& s = sim.state();
  out.strands = s.strands(), out.masses_per_strand = s.masses_per_strand;
  if (sim.groom()) {
    out.groom = *sim.groom();
    out.groom->state = {};
  }

  const TriMesh& surface = sc.collision.surface == CollisionSurface::head ? package.head : package.scalp;
  AccuracyTrack referee(AccuracyProbe(surface, drape_centre(package.scalp),
                                      sc.collision.hair == HairCollision::none ? 0.0 : sc.collision.hair_tolerance_m));
  RunAccuracy& acc = out.accuracy;
  acc.root_pairs = referee.probe().root_pairs(s);
  const auto measure = [&]() {
    const auto start = Clock::now();
    const FrameAccuracy a = referee.measure(s, motion(sim.t_s()), sc.physics, scene_threads(sc));
    out.timings.measure_s += seconds_since(start);
    acc.max_stretch = std::max(acc.max_stretch, a.max_stretch), acc.p99_stretch = std::max(acc.p99_stretch, a.p99_stretch);
    acc.max_beneath = std::max(acc.max_beneath, a.beneath), acc.frames_with_beneath += a.beneath > 0;
    acc.entered_around += a.entered_around, acc.entered_after_parent += a.entered_after_parent;
    acc.entered_through += a.entered_through;
    acc.energy_end_j = a.energy_j;
    acc.energy_max_drift_j = std::max(acc.energy_max_drift_j, std::abs(a.energy_j - acc.energy_start_j));
    return a;
  };
  const int frames = scene_frames(sc);
  const std::set<int> renders(sc.outputs.render_frames.begin(), sc.outputs.render_frames.end());
  RunFrame f;
  const auto emit = [&](int index, const FrameStats& stats, const FrameAccuracy& a) {
    f.index = index, f.t_s = sim.t_s(), f.pose = motion(f.t_s), f.accuracy = a, f.render = renders.count(index) > 0;
    f.scalp_contacts = stats.scalp_contacts, f.hair_pairs = stats.hair_pairs, f.hair_crossings = stats.hair_crossings;
    positions_as_float(s, f.positions);
    if (keep) keep(f);
  };
  const FrameAccuracy first = measure();
  acc.energy_start_j = acc.energy_end_j = first.energy_j, acc.energy_max_drift_j = 0;
  emit(0, {}, first);
  for (int frame = 1; frame <= frames; ++frame) {
    throw_if_interrupted();  // Ctrl-C takes effect between frames
    const auto frame_start = Clock::now();
    const FrameStats stats = sim.advance();
    const double ms = ms_since(frame_start);
    out.timings.simulate_s += 1e-3 * ms, out.timings.max_frame_ms = std::max(out.timings.max_frame_ms, ms);
    out.timings.frames_on_all_threads += sim.last_frame_threads() > 1;
    out.frames = frame;
    if ((out.blow_up = find_blow_up(s, frame))) {
      out.blow_up->cause = likely_blow_up_cause(sc, s);
      break;
    }
    acc.close_pairs_found += stats.last_hair_pairs;
    acc.hair_crossings += stats.hair_crossings, acc.strands_stopped += stats.strands_stopped;
    acc.hair_crossings_left += stats.hair_crossings_left;
    const FrameAccuracy a = measure();
    acc.pairs_under_tolerance += a.pairs_under_tolerance;  // against the pairs this frame's substeps found
    if (frame % sc.outputs.frames_every == 0 || renders.count(frame) > 0) emit(frame, stats, a);
    if (progress) progress(frame, frames);
  }
  return out;
}

double pairs_left_share(const RunSummary& r, bool without_root_pairs) {
  const RunAccuracy& a = r.accuracy;
  const long long roots = without_root_pairs ? (long long)a.root_pairs.under_tolerance * r.frames : 0;
  const long long found = a.close_pairs_found - roots;
  return found > 0 ? double(a.pairs_under_tolerance - roots) / double(found) : 0.0;
}

std::vector<RunFrame> run_scene_frames(const Scene& scene, const Package& package, RunSummary* summary) {
  std::vector<RunFrame> frames;
  const RunSummary s = run_scene(scene, package, [&](const RunFrame& f) { frames.push_back(f); });
  if (summary) *summary = s;
  return frames;
}

}  // namespace hairlod
