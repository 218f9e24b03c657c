#include "sim/studies/lod_plan.h"

#include <cmath>
#include <map>
#include <memory>
#include <numbers>

#include "core/stopwatch.h"
#include "core/error.h"
#include "geometry/triangle_quality.h"
#include "render/image_error.h"
#include "render/offscreen_gl.h"
#include "render/render_scene.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/lod/guide_interpolation.h"
#include "sim/lod/hair_geometry.h"
#include "sim/lod/hair_view.h"
#include "sim/lod/lod_geometry.h"
#include "sim/scene/run_scene.h"

namespace hairlod {
namespace {

using Clock = SteadyClock;
using Vec3 = Eigen::Vector3f;

// A scene run with `guides` skeletons, keeping the sample frames.
struct GuideRun {
  int guides = 0;
  RunResult run;
  std::map<int, const RunFrame*> at;   // frame index -> kept frame
  std::vector<Vec3> roots_head;        // per skeleton
  std::vector<int> region;             // per skeleton
  double sim_ms = 0;                   // per frame
};

std::vector<std::string> region_names(int regions) {
  if (regions == 1) return {"head"};
  if (regions == 4) return {"front", "left", "back", "right"};
  std::vector<std::string> out;
  for (int r = 0; r < regions; ++r) out.push_back("azimuth " + std::to_string(360 * r / regions));
  return out;
}

// Azimuth sector about the vertical axis through `centre`: sector 0 centred on the face (+Z), then towards +X.
int region_of(const Vec3& root, const Vec3& centre, int regions) {
  const double a = std::atan2(double(root.x() - centre.x()), double(root.z() - centre.z())) * 180 / std::numbers::pi;
  const double width = 360.0 / regions;
  const double shifted = std::fmod(a + width / 2 + 720.0, 360.0);
  return std::min(regions - 1, int(shifted / width));
}

// The strands of `x` (n points each) whose region is r.
std::vector<Vec3> strands_in(const std::vector<Vec3>& x, int n, const std::vector<int>& region, int r) {
  std::vector<Vec3> out;
  for (size_t s = 0; s < region.size(); ++s)
    if (region[s] == r) out.insert(out.end(), x.begin() + long(s) * n, x.begin() + long(s + 1) * n);
  return out;
}

}  // namespace

PlanResult plan_levels(const PlanRequest& req, const std::function<void(const std::string&)>& progress) {
  const auto say = [&](const std::string& m) {
    if (progress) progress(m);
  };
  if (!(req.budget > 0 && req.budget < 1)) throw Error("plan: the error budget must be in (0, 1)");
  if (req.samples < 1 || req.samples > 50) throw Error("plan: samples must be 1 to 50");
  if (req.regions < 1 || req.regions > 8) throw Error("plan: regions must be 1 to 8");
  const Scene& sc = req.scene;
  const int n_ref = sc.hair.strands, n = sc.hair.masses;
  if (sc.hair.representation != Representation::strands)
    throw Error("plan: the scene's hair.representation must be strands (the all-strands reference)");

  PlanResult out;
  out.reference_strands = n_ref, out.masses = n, out.budget = req.budget;
  out.region_names = region_names(req.regions);

  // Sample frames, evenly over the run.
  const int frames = scene_frames(sc);
  std::vector<int> sample_frames;
  for (int i = 0; i < req.samples; ++i)
    sample_frames.push_back(req.samples == 1 ? frames : int(std::lround(double(i) * frames / (req.samples - 1))));

  // One run per guide count.
  std::vector<int> counts;
  for (int d : req.divisors) {
    const int g = n_ref / std::max(1, d);
    if (g >= 8 && std::find(counts.begin(), counts.end(), g) == counts.end()) counts.push_back(g);
  }
  if (counts.empty() || counts.front() != n_ref) throw Error("plan: the divisors must start with 1 (the reference)");
  std::vector<GuideRun> runs(counts.size());
  Vec3 centre_head = Vec3::Zero();
  for (size_t k = 0; k < counts.size(); ++k) {
    say("simulating " + std::to_string(counts[k]) + " skeletons x " + std::to_string(n) + " masses for " +
        std::to_string(frames) + " frames");
    Scene s = sc;
    s.hair.strands = counts[k];
    s.outputs.frames_every = 1'000'000;
    s.outputs.render_frames = sample_frames;
    GuideRun& g = runs[k];
    g.guides = counts[k];
    g.run = run_scene(s, nullptr);
    if (!g.run.finite) throw Error("plan: the simulation of " + std::to_string(counts[k]) + " skeletons blew up");
    g.sim_ms = 1e3 * g.run.timings.simulate_s / g.run.frames;
    for (const RunFrame& f : g.run.kept) g.at[f.index] = &f;
    centre_head = drape_centre(g.run.package.scalp).cast<float>();
    const RunFrame& first = g.run.kept.front();
    const Eigen::Isometry3f to_head = first.pose.inverse().cast<float>();
    for (size_t sk = 0; sk < size_t(g.guides); ++sk) {
      g.roots_head.push_back(to_head * first.positions[sk * size_t(n)]);
      g.region.push_back(region_of(g.roots_head.back(), centre_head, req.regions));
    }
  }
  const GuideRun& ref = runs.front();
  out.region_share.assign(size_t(req.regions), 0.0);
  for (int r : ref.region) out.region_share[size_t(r)] += 1.0 / n_ref;

  // Candidates: the reference, then every level at every smaller guide count (a cluster or strip per
  // reference strand would model far more hair than the reference has).
  for (size_t k = 0; k < runs.size(); ++k)
    for (HairLevel level : {HairLevel::strands, HairLevel::clusters, HairLevel::strips}) {
      if (k == 0 && level != HairLevel::strands) continue;
      PlanCandidate c;
      c.level = level, c.guides = runs[k].guides, c.sim_ms = runs[k].sim_ms;
      out.candidates.push_back(c);
    }
  const size_t nc = out.candidates.size();
  auto run_of = [&](const PlanCandidate& c) -> const GuideRun& {
    for (const GuideRun& g : runs)
      if (g.guides == c.guides) return g;
    throw Error("plan: no run for a candidate");
  };

  // Ties of the reference's strands to each smaller guide set.
  std::map<int, GuideTies> ties;
  for (size_t k = 1; k < runs.size(); ++k) ties[runs[k].guides] = tie_to_guides(runs[k].roots_head, n, ref.roots_head, n);
  const double scalp_area = surface_area(ref.run.package.scalp);

  // Every candidate's geometry builder, made once (a strip's stencil is computed in it), reused frame after frame.
  std::vector<std::unique_ptr<LodGeometry>> lods(nc);
  for (size_t c = 0; c < nc; ++c)
    if (out.candidates[c].level != HairLevel::strands)
      lods[c] = std::make_unique<LodGeometry>(n, 1, lod_style_for(scalp_area, out.candidates[c].guides));
  std::vector<LodPrimitives> built(size_t(req.regions));
  // Candidate c's hair at a frame, region by region (kept: copied out for the pictures; else only timed).
  auto build_hair = [&](size_t c, int frame, const Vec3& centre_world, bool kept) {
    const PlanCandidate& cand = out.candidates[c];
    const GuideRun& g = run_of(cand);
    const RunFrame& f = *g.at.at(frame);
    std::vector<std::vector<GlPrimitive>> hair(size_t(req.regions));
    if (cand.level == HairLevel::strands) {
      std::vector<Vec3> x;
      if (g.guides == n_ref) x = f.positions;
      else interpolate_strands(ties.at(g.guides), f.positions, f.pose.cast<float>(), x, scene_threads(sc));
      for (int r = 0; r < req.regions; ++r) {
        write_strand_lines(strands_in(x, n, ref.region, r), n, built[size_t(r)].strands);
        if (kept) hair[size_t(r)].push_back(built[size_t(r)].strands);
      }
    } else {
      for (int r = 0; r < req.regions; ++r) {
        const std::vector<Vec3> part = strands_in(f.positions, n, g.region, r);
        lods[c]->build_into(part, std::vector<HairLevel>(part.size() / size_t(n), cand.level), centre_world,
                            built[size_t(r)]);
        if (kept)
          for (const GlPrimitive* p : built[size_t(r)].drawn()) hair[size_t(r)].push_back(*p);
      }
    }
    return hair;
  };
  auto centre_at = [&](int frame) { return Vec3(ref.at.at(frame)->pose.cast<float>() * centre_head); };

  // Build costs first (every candidate at every sample, timed), so the choice knows them.
  say("timing the geometry of " + std::to_string(nc) + " candidates at " + std::to_string(sample_frames.size()) +
      " frames");
  for (size_t c = 0; c < nc; ++c)
    for (int frame : sample_frames) {
      build_hair(c, frame, centre_at(frame), false);  // warm: buffers at their size
      const auto t0 = Clock::now();
      build_hair(c, frame, centre_at(frame), false);
      out.candidates[c].build_ms += ms_since(t0) / double(sample_frames.size());
    }

  const OffscreenGl gl;
  out.renderer = gl.renderer();
  OffscreenRenderer renderer;
  for (int frame : sample_frames) {
    PlanSample ps;
    ps.frame = frame;
    const RunFrame& rf = *ref.at.at(frame);
    ps.t_s = rf.t_s;
    const std::vector<GlPrimitive> head = posed_head_primitives(ref.run.package, rf.pose);
    RenderRequest rr;
    rr.width = sc.outputs.render_size[0], rr.height = sc.outputs.render_size[1];
    rr.kajiya_kay = sc.render.kajiya_kay;
    rr.camera = scene_camera(sc.render, rf.t_s);
    if (!rr.camera) rr.camera = framing_camera(head, View::side);
    ps.distance_m = (rr.camera->eye - rr.camera->target).norm();
    char line[160];
    std::snprintf(line, sizeof line, "frame %d (t %.2f s, camera %.2f m): %zu candidates x %d regions", frame, rf.t_s,
                  ps.distance_m, nc, req.regions);
    say(line);
    std::vector<std::vector<std::vector<GlPrimitive>>> hair(nc);  // [candidate][region]
    for (size_t c = 0; c < nc; ++c) hair[c] = build_hair(c, frame, centre_at(frame), true);
    auto picture = [&](const std::vector<int>& choice) {
      std::vector<const GlPrimitive*> prims = {&head[0], &head[1]};
      for (int r = 0; r < req.regions; ++r)
        for (const GlPrimitive& p : hair[size_t(choice[size_t(r)])][size_t(r)]) prims.push_back(&p);
      return renderer.render(prims, rr);
    };
    const std::vector<int> all_reference(size_t(req.regions), 0);
    ps.reference_image = picture(all_reference);
    ps.whole_error.assign(nc, 0.0);
    ps.region_error.assign(size_t(req.regions), std::vector<double>(nc, 0.0));
    for (size_t c = 0; c < nc; ++c) {
      const auto t0 = Clock::now();
      ps.whole_images.push_back(picture(std::vector<int>(size_t(req.regions), int(c))));
      out.candidates[c].draw_ms += ms_since(t0) / double(sample_frames.size());
      ps.whole_error[c] = image_error(ps.whole_images.back(), ps.reference_image);
      if (c == 0) continue;
      for (int r = 0; r < req.regions; ++r) {
        std::vector<int> mix = all_reference;
        mix[size_t(r)] = int(c);
        ps.region_error[size_t(r)][c] = image_error(picture(mix), ps.reference_image);
      }
    }
    // The choice: the least lambda whose predicted error is within the budget, then the measured one.
    ps.choice = all_reference;
    ps.plan_image = ps.reference_image;
    std::vector<int> tried;
    for (double lambda = 1e-3; lambda < 1e12; lambda *= 1.25) {
      std::vector<int> choice(size_t(req.regions), 0);
      double predicted = 0;
      for (int r = 0; r < req.regions; ++r) {
        double best = 1e300;
        for (size_t c = 0; c < nc; ++c) {
          const double v = out.region_share[size_t(r)] * out.candidates[c].cost_ms() + lambda * ps.region_error[size_t(r)][c];
          if (v < best) best = v, choice[size_t(r)] = int(c);
        }
        predicted += ps.region_error[size_t(r)][size_t(choice[size_t(r)])];
      }
      if (predicted > req.budget || choice == tried) continue;
      tried = choice;
      RgbaImage img = picture(choice);
      const double measured = image_error(img, ps.reference_image);
      if (measured > req.budget) continue;
      ps.choice = choice, ps.predicted_error = predicted, ps.plan_error = measured, ps.plan_image = std::move(img);
      break;
    }
    auto cost_of = [&](const std::vector<int>& choice) {
      double cost = 0;
      for (int r = 0; r < req.regions; ++r) cost += out.region_share[size_t(r)] * out.candidates[size_t(choice[size_t(r)])].cost_ms();
      return cost;
    };
    // One model for the whole head, measured within the budget, may be cheaper than the mix: the
    // regions' errors do not add up exactly.
    for (size_t c = 1; c < nc; ++c) {
      const std::vector<int> uniform(size_t(req.regions), int(c));
      if (ps.whole_error[c] > req.budget || cost_of(uniform) >= cost_of(ps.choice)) continue;
      ps.choice = uniform, ps.plan_error = ps.whole_error[c], ps.plan_image = ps.whole_images[c];
      ps.predicted_error = 0;
      for (int r = 0; r < req.regions; ++r) ps.predicted_error += ps.region_error[size_t(r)][c];
    }
    ps.reference_cost_ms = out.candidates[0].cost_ms();
    ps.plan_cost_ms = cost_of(ps.choice);
    out.samples.push_back(std::move(ps));
  }
  return out;
}

}  // namespace hairlod
