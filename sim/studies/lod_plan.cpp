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
  std::map<int, RunFrame> at;   // frame index -> kept frame
  std::vector<Vec3> roots_head;  // per skeleton
  std::vector<int> region;       // per skeleton
  double sim_ms = 0;             // per frame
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

// Sample frames, evenly over the run.
std::vector<int> sample_frames_of(const Scene& sc, int samples) {
  const int frames = scene_frames(sc);
  std::vector<int> out;
  for (int i = 0; i < samples; ++i)
    out.push_back(samples == 1 ? frames : int(std::lround(double(i) * frames / (samples - 1))));
  return out;
}

// One run per guide count (the reference first), keeping the sample frames.
std::vector<GuideRun> simulate_guide_runs(const PlanRequest& req, const Package& package,
                                          const std::vector<int>& sample_frames, const Vec3& centre_head,
                                          const std::function<void(const std::string&)>& say) {
  const Scene& sc = req.scene;
  const int n_ref = sc.hair.strands, n = sc.hair.masses;
  std::vector<int> counts;
  for (int d : req.divisors) {
    const int g = n_ref / std::max(1, d);
    if (g >= 8 && std::find(counts.begin(), counts.end(), g) == counts.end()) counts.push_back(g);
  }
  if (counts.empty() || counts.front() != n_ref) throw Error("plan: the divisors must start with 1 (the reference)");
  std::vector<GuideRun> runs(counts.size());
  for (size_t k = 0; k < counts.size(); ++k) {
    say("simulating " + std::to_string(counts[k]) + " skeletons x " + std::to_string(n) + " masses for " +
        std::to_string(scene_frames(sc)) + " frames");
    Scene s = sc;
    s.hair.strands = counts[k];
    s.outputs.frames_every = 1'000'000;
    s.outputs.render_frames = sample_frames;
    GuideRun& g = runs[k];
    g.guides = counts[k];
    const RunSummary run = run_scene(s, package, [&](const RunFrame& f) { g.at[f.index] = f; });
    if (run.blow_up) throw Error("plan: with " + std::to_string(counts[k]) + " skeletons, " + run.blow_up->message());
    g.sim_ms = 1e3 * run.timings.simulate_s / run.frames;
    const RunFrame& first = g.at.begin()->second;
    const Eigen::Isometry3f to_head = first.pose.inverse().cast<float>();
    for (size_t sk = 0; sk < size_t(g.guides); ++sk) {
      g.roots_head.push_back(to_head * first.positions[sk * size_t(n)]);
      g.region.push_back(region_of(g.roots_head.back(), centre_head, req.regions));
    }
  }
  return runs;
}

// The reference, then every level at every smaller guide count (a cluster or
// strip per reference strand would model far more hair than the reference has).
std::vector<PlanCandidate> candidates_of(const std::vector<GuideRun>& runs) {
  std::vector<PlanCandidate> out;
  for (size_t k = 0; k < runs.size(); ++k)
    for (HairLevel level : {HairLevel::strands, HairLevel::clusters, HairLevel::strips}) {
      if (k == 0 && level != HairLevel::strands) continue;
      PlanCandidate c;
      c.level = level, c.guides = runs[k].guides, c.sim_ms = runs[k].sim_ms;
      out.push_back(c);
    }
  return out;
}

// Every candidate's hair at a sample frame, region by region: interpolated
// strands from the ties of the reference's strands to each smaller guide
// set, or surfaces from each candidate's geometry builder (made once, a
// strip's stencil is computed in it, reused frame after frame).
class CandidateHair {
 public:
  CandidateHair(const PlanRequest& req, const std::vector<GuideRun>& runs, const std::vector<PlanCandidate>& candidates,
                double scalp_area)
      : req_(req), runs_(runs), candidates_(candidates), n_(req.scene.hair.masses), built_(size_t(req.regions)) {
    for (size_t k = 1; k < runs.size(); ++k)
      ties_[runs[k].guides] = tie_to_guides(runs[k].roots_head, n_, runs.front().roots_head, n_);
    lods_.resize(candidates.size());
    for (size_t c = 0; c < candidates.size(); ++c)
      if (candidates[c].level != HairLevel::strands)
        lods_[c] = std::make_unique<LodGeometry>(n_, 1, lod_style_for(scalp_area, candidates[c].guides));
  }

  // Candidate c's primitives per region (copied out when kept, for the pictures; else only built, to be timed).
  std::vector<std::vector<GlPrimitive>> build(size_t c, int frame, const Vec3& centre_world, bool kept) {
    const PlanCandidate& cand = candidates_[c];
    const GuideRun& g = run_of(cand.guides);
    const GuideRun& ref = runs_.front();
    const RunFrame& f = g.at.at(frame);
    std::vector<std::vector<GlPrimitive>> hair(size_t(req_.regions));
    if (cand.level == HairLevel::strands) {
      std::vector<Vec3> x;
      if (g.guides == ref.guides) x = f.positions;
      else interpolate_strands(ties_.at(g.guides), f.positions, f.pose.cast<float>(), x, scene_threads(req_.scene));
      for (int r = 0; r < req_.regions; ++r) {
        write_strand_lines(strands_in(x, n_, ref.region, r), n_, built_[size_t(r)].strands);
        if (kept) hair[size_t(r)].push_back(built_[size_t(r)].strands);
      }
      return hair;
    }
    for (int r = 0; r < req_.regions; ++r) {
      const std::vector<Vec3> part = strands_in(f.positions, n_, g.region, r);
      lods_[c]->build_into(part, std::vector<HairLevel>(part.size() / size_t(n_), cand.level), centre_world,
                           built_[size_t(r)]);
      if (kept)
        for (const GlPrimitive* p : built_[size_t(r)].drawn()) hair[size_t(r)].push_back(*p);
    }
    return hair;
  }

 private:
  const GuideRun& run_of(int guides) const {
    for (const GuideRun& g : runs_)
      if (g.guides == guides) return g;
    throw Error("plan: no run for a candidate");
  }

  const PlanRequest& req_;
  const std::vector<GuideRun>& runs_;
  const std::vector<PlanCandidate>& candidates_;
  int n_;
  std::map<int, GuideTies> ties_;
  std::vector<std::unique_ptr<LodGeometry>> lods_;
  std::vector<LodPrimitives> built_;
};

// Cost per frame of a choice (a candidate per region), regions weighted by their share of the roots.
double cost_of(const PlanResult& out, const std::vector<int>& choice) {
  double cost = 0;
  for (size_t r = 0; r < choice.size(); ++r) cost += out.region_share[r] * out.candidates[size_t(choice[r])].cost_ms();
  return cost;
}

// The choice at one sample: the least lambda whose predicted error is within
// the budget and whose picture's measured error is too; then a single
// candidate for the whole head when it is within the budget and cheaper.
void choose(const PlanResult& out, double budget, const std::function<RgbaImage(const std::vector<int>&)>& picture,
            PlanSample& ps) {
  const size_t regions = ps.region_error.size(), nc = out.candidates.size();
  ps.choice.assign(regions, 0);
  ps.plan_image = ps.reference_image;
  std::vector<int> tried;
  for (double lambda = 1e-3; lambda < 1e12; lambda *= 1.25) {
    std::vector<int> choice(regions, 0);
    double predicted = 0;
    for (size_t r = 0; r < regions; ++r) {
      double best = 1e300;
      for (size_t c = 0; c < nc; ++c) {
        const double v = out.region_share[r] * out.candidates[c].cost_ms() + lambda * ps.region_error[r][c];
        if (v < best) best = v, choice[r] = int(c);
      }
      predicted += ps.region_error[r][size_t(choice[r])];
    }
    if (predicted > budget || choice == tried) continue;
    tried = choice;
    RgbaImage img = picture(choice);
    const double measured = image_error(img, ps.reference_image);
    if (measured > budget) continue;
    ps.choice = choice, ps.predicted_error = predicted, ps.plan_error = measured, ps.plan_image = std::move(img);
    break;
  }
  // The regions' errors do not add up exactly: one model may be cheaper than the mix.
  for (size_t c = 1; c < nc; ++c) {
    const std::vector<int> uniform(regions, int(c));
    if (ps.whole_error[c] > budget || cost_of(out, uniform) >= cost_of(out, ps.choice)) continue;
    ps.choice = uniform, ps.plan_error = ps.whole_error[c], ps.plan_image = ps.whole_images[c];
    ps.predicted_error = 0;
    for (size_t r = 0; r < regions; ++r) ps.predicted_error += ps.region_error[r][c];
  }
  ps.reference_cost_ms = out.candidates[0].cost_ms();
  ps.plan_cost_ms = cost_of(out, ps.choice);
}

}  // namespace

PlanResult plan_levels(const PlanRequest& req, const Package& package,
                       const std::function<void(const std::string&)>& progress) {
  const auto say = [&](const std::string& m) {
    if (progress) progress(m);
  };
  if (!(req.budget > 0 && req.budget < 1)) throw Error("plan: the error budget must be in (0, 1)");
  if (req.samples < 1 || req.samples > 50) throw Error("plan: samples must be 1 to 50");
  if (req.regions < 1 || req.regions > 8) throw Error("plan: regions must be 1 to 8");
  const Scene& sc = req.scene;
  const int n_ref = sc.hair.strands;
  if (sc.representation != Representation::strands)
    throw Error("plan: the scene's hair.representation must be strands (the all-strands reference)");

  PlanResult out;
  out.reference_strands = n_ref, out.masses = sc.hair.masses, out.budget = req.budget;
  out.region_names = region_names(req.regions);
  const std::vector<int> sample_frames = sample_frames_of(sc, req.samples);
  const Vec3 centre_head = drape_centre(package.scalp).cast<float>();
  const std::vector<GuideRun> runs = simulate_guide_runs(req, package, sample_frames, centre_head, say);
  const GuideRun& ref = runs.front();
  out.region_share.assign(size_t(req.regions), 0.0);
  for (int r : ref.region) out.region_share[size_t(r)] += 1.0 / n_ref;
  out.candidates = candidates_of(runs);
  const size_t nc = out.candidates.size();
  CandidateHair hair(req, runs, out.candidates, surface_area(package.scalp));
  auto centre_at = [&](int frame) { return Vec3(ref.at.at(frame).pose.cast<float>() * centre_head); };

  // Build costs first (every candidate at every sample, timed), so the choice knows them.
  say("timing the geometry of " + std::to_string(nc) + " candidates at " + std::to_string(sample_frames.size()) +
      " frames");
  for (size_t c = 0; c < nc; ++c)
    for (int frame : sample_frames) {
      hair.build(c, frame, centre_at(frame), false);  // warm: buffers at their size
      const auto t0 = Clock::now();
      hair.build(c, frame, centre_at(frame), false);
      out.candidates[c].build_ms += ms_since(t0) / double(sample_frames.size());
    }

  // Every sample rendered with every candidate, whole and region by region, against the reference.
  const OffscreenGl gl;
  out.renderer = gl.renderer();
  OffscreenRenderer renderer;
  for (int frame : sample_frames) {
    PlanSample ps;
    ps.frame = frame;
    const RunFrame& rf = ref.at.at(frame);
    ps.t_s = rf.t_s;
    const std::vector<GlPrimitive> head = posed_head_primitives(package, rf.pose);
    RenderRequest rr;
    rr.width = sc.outputs.render_size_px[0], rr.height = sc.outputs.render_size_px[1];
    rr.kajiya_kay = sc.render.kajiya_kay;
    rr.camera = scene_camera(sc.render, rf.t_s);
    if (!rr.camera) rr.camera = framing_camera(head, View::side);
    ps.distance_m = (rr.camera->eye - rr.camera->target).norm();
    char line[160];
    std::snprintf(line, sizeof line, "frame %d (t %.2f s, camera %.2f m): %zu candidates x %d regions", frame, rf.t_s,
                  ps.distance_m, nc, req.regions);
    say(line);
    std::vector<std::vector<std::vector<GlPrimitive>>> prims(nc);  // [candidate][region]
    for (size_t c = 0; c < nc; ++c) prims[c] = hair.build(c, frame, centre_at(frame), true);
    auto picture = [&](const std::vector<int>& choice) {
      std::vector<const GlPrimitive*> drawn = {&head[0], &head[1]};
      for (int r = 0; r < req.regions; ++r)
        for (const GlPrimitive& p : prims[size_t(choice[size_t(r)])][size_t(r)]) drawn.push_back(&p);
      return renderer.render(drawn, rr);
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
    choose(out, req.budget, picture, ps);
    out.samples.push_back(std::move(ps));
  }
  return out;
}

}  // namespace hairlod
