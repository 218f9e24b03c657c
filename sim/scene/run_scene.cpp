#include "sim/scene/run_scene.h"

#include <set>

#include "core/stopwatch.h"
#include "sim/physics/forces.h"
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
  const HairState& s = sim.state();
  out.strands = s.strands(), out.masses_per_strand = s.masses_per_strand;

  const int frames = scene_frames(sc);
  const std::set<int> renders(sc.outputs.render_frames.begin(), sc.outputs.render_frames.end());
  RunFrame f;
  const auto emit = [&](int index, const FrameStats& stats) {
    f.index = index, f.t_s = sim.t_s(), f.pose = motion(f.t_s);
    f.scalp_contacts = stats.scalp_contacts, f.hair_pairs = stats.hair_pairs;
    positions_as_float(s, f.positions);
    if (keep) keep(f);
  };
  emit(0, {});
  for (int frame = 1; frame <= frames; ++frame) {
    const auto frame_start = Clock::now();
    const FrameStats stats = sim.advance();
    const double ms = ms_since(frame_start);
    out.timings.simulate_s += 1e-3 * ms, out.timings.max_frame_ms = std::max(out.timings.max_frame_ms, ms);
    out.frames = frame;
    bool finite = true;
    for (const auto& x : s.x) finite = finite && x.allFinite();
    if (!finite) {
      out.finite = false, out.first_bad_frame = frame;
      break;
    }
    out.max_stretch = std::max(out.max_stretch, max_stretch(s));
    if (frame % sc.outputs.frames_every == 0 || renders.count(frame)) emit(frame, stats);
    if (progress) progress(frame, frames);
  }
  return out;
}

std::vector<RunFrame> run_scene_frames(const Scene& scene, const Package& package, RunSummary* summary) {
  std::vector<RunFrame> frames;
  const RunSummary s = run_scene(scene, package, [&](const RunFrame& f) { frames.push_back(f); });
  if (summary) *summary = s;
  return frames;
}

}  // namespace hairlod
