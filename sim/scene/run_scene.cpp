#include "sim/scene/run_scene.h"

#include <cmath>
#include <set>

#include "core/stopwatch.h"
#include "sim/physics/forces.h"
#include "sim/scene/head_motion.h"
#include "sim/physics/integrators.h"
#include "sim/scene/scene_sim.h"

namespace hairlod {

using Clock = SteadyClock;

RunResult run_scene(const Scene& sc, const std::function<void(int, int)>& progress) {
  RunResult out;
  const Eigen::Isometry3d start = world_from_head(sc.motion, 0);
  SceneSim sim(sc, start);
  out.package = sim.package();
  out.timings.open_s = sim.open_s, out.timings.grow_s = sim.grow_s, out.timings.settle_s = sim.settle_s;
  const HairState& s = sim.state();
  out.strands = s.strands(), out.masses_per_strand = s.masses_per_strand;

  const auto t0 = Clock::now();
  const int frames = scene_frames(sc);
  out.frames = frames;
  const std::set<int> renders(sc.outputs.render_frames.begin(), sc.outputs.render_frames.end());
  auto keep = [&](int index, double t, const Eigen::Isometry3d& pose, int contacts, int pairs) {
    RunFrame f{index, t, pose, {}, contacts, pairs};
    positions_as_float(s, f.positions);
    out.kept.push_back(std::move(f));
  };
  keep(0, 0, start, 0, 0);
  const auto motion = [&](double time) { return world_from_head(sc.motion, time); };
  double t = 0;
  for (int frame = 1; frame <= frames; ++frame) {
    const auto frame_start = Clock::now();
    const FrameStats stats = sim.advance(t, motion);
    out.timings.max_frame_ms = std::max(out.timings.max_frame_ms, ms_since(frame_start));
    out.max_stretch = std::max(out.max_stretch, max_stretch(s));
    for (const auto& x : s.x) out.finite = out.finite && x.allFinite();
    if (frame % sc.outputs.frames_every == 0 || renders.count(frame))
      keep(frame, t, world_from_head(sc.motion, t), stats.scalp_contacts, stats.hair_pairs);
    if (progress) progress(frame, frames);
  }
  out.timings.simulate_s = seconds_since(t0);
  return out;
}

}  // namespace hairlod
