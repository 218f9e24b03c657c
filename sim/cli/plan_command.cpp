#include "sim/cli/plan_command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/machine.h"
#include "io/atomic_write.h"
#include "io/run_plot.h"
#include "render/bitmap_text.h"
#include "sim/studies/lod_plan.h"

namespace hairlod {
namespace {

std::string label(const PlanCandidate& c) { return std::string(hair_level_name(c.level)) + " " + std::to_string(c.guides); }

// Pictures of one size in a grid, `columns` across, each with its caption drawn in its top-left corner.
RgbaImage grid(const std::vector<RgbaImage>& images, const std::vector<std::string>& captions, int columns) {
  RgbaImage out;
  if (images.empty()) return out;
  const int w = images[0].width, h = images[0].height, rows = (int(images.size()) + columns - 1) / columns;
  out.width = w * std::min(columns, int(images.size())), out.height = h * rows;
  out.pixels.assign(size_t(out.width) * size_t(out.height) * 4, 255);
  const uint8_t ink[4] = {20, 20, 20, 255}, paper[4] = {255, 255, 255, 255};
  for (size_t i = 0; i < images.size(); ++i) {
    const int x0 = int(i % size_t(columns)) * w, y0 = int(i / size_t(columns)) * h;
    for (int y = 0; y < h; ++y)
      std::copy_n(&images[i].pixels[size_t(y) * size_t(w) * 4], size_t(w) * 4,
                  &out.pixels[(size_t(y0 + y) * size_t(out.width) + size_t(x0)) * 4]);
    draw_text(out, x0 + 6, y0 + 6, captions[i], 2, ink, paper);
  }
  return out;
}

std::string percent(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f %%", 100 * x);
  return b;
}

std::string markdown(const PlanResult& r) {
  std::ostringstream out;
  char line[512];
  out << "Reference: " << r.reference_strands << " simulated strands x " << r.masses
      << " masses. Error budget " << percent(r.budget) << " (mean luminance difference on the subject's pixels, "
      << "2x2 blocks). Cost: simulation + geometry per frame, measured in this run.\n\n";
  out << "| candidate | sim ms | geometry ms | cost ms | draw ms (llvmpipe) |\n|---|---|---|---|---|\n";
  for (const PlanCandidate& c : r.candidates) {
    std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.2f | %.1f |\n", label(c).c_str(), c.sim_ms, c.build_ms,
                  c.cost_ms(), c.draw_ms);
    out << line;
  }
  out << "\n| frame | camera m |";
  for (const std::string& n : r.region_names) out << ' ' << n << " |";
  out << " plan error (predicted) | plan ms | all strands ms | saved |\n|---|---|";
  for (size_t i = 0; i < r.region_names.size(); ++i) out << "---|";
  out << "---|---|---|---|\n";
  for (const PlanSample& s : r.samples) {
    std::snprintf(line, sizeof line, "| %d | %.2f |", s.frame, s.distance_m);
    out << line;
    for (int c : s.choice) out << ' ' << label(r.candidates[size_t(c)]) << " |";
    std::snprintf(line, sizeof line, " %s (%s) | %.2f | %.2f | %.0f %% |\n", percent(s.plan_error).c_str(),
                  percent(s.predicted_error).c_str(), s.plan_cost_ms, s.reference_cost_ms,
                  100 * (1 - s.plan_cost_ms / s.reference_cost_ms));
    out << line;
  }
  return out.str();
}

nlohmann::json to_json(const PlanResult& r, const std::string& command) {
  nlohmann::json candidates = nlohmann::json::array(), samples = nlohmann::json::array();
  for (const PlanCandidate& c : r.candidates)
    candidates.push_back({{"level", hair_level_name(c.level)}, {"guides", c.guides}, {"sim_ms", c.sim_ms},
                          {"build_ms", c.build_ms}, {"cost_ms", c.cost_ms()}, {"draw_ms", c.draw_ms}});
  for (const PlanSample& s : r.samples) {
    nlohmann::json choice = nlohmann::json::array();
    for (size_t k = 0; k < s.choice.size(); ++k)
      choice.push_back({{"region", r.region_names[k]}, {"candidate", s.choice[k]},
                        {"level", hair_level_name(r.candidates[size_t(s.choice[k])].level)},
                        {"guides", r.candidates[size_t(s.choice[k])].guides}});
    samples.push_back({{"frame", s.frame}, {"t_s", s.t_s}, {"camera_distance_m", s.distance_m},
                       {"whole_error", s.whole_error}, {"region_error", s.region_error}, {"choice", choice},
                       {"predicted_error", s.predicted_error}, {"plan_error", s.plan_error},
                       {"plan_cost_ms", s.plan_cost_ms}, {"reference_cost_ms", s.reference_cost_ms},
                       {"saved", 1 - s.plan_cost_ms / s.reference_cost_ms}});
  }
  return {{"command", command},
          {"machine", {{"cpu", cpu_model()}, {"hardware_threads", hardware_threads()}, {"renderer", r.renderer}}},
          {"reference_strands", r.reference_strands}, {"masses", r.masses}, {"budget", r.budget},
          {"error", "mean |luminance difference| (0..1) over the subject's pixels, 2x2 blocks, against the all-strands picture"},
          {"cost", "simulation + geometry ms per frame (drawing measured, not counted: llvmpipe)"},
          {"regions", {{"names", r.region_names}, {"share_of_roots", r.region_share}}},
          {"candidates", candidates}, {"samples", samples}};
}

}  // namespace

void add_plan_command(CLI::App& app) {
  struct Options {
    std::string scene, out;
    PlanRequest req;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "The least level-of-detail model the scene's camera path needs: at camera samples along the run,\n"
      "which representation (strands interpolated from guides, clusters, strips) and how many simulated\n"
      "skeletons each head region needs to keep the picture within --budget of the all-strands picture\n"
      "(the scene's hair.strands simulated and drawn as strands), and the cost that saves. Cost is\n"
      "measured: simulation + geometry per frame. Writes DIR/plan.json, plan.md, cost_error.png (cost\n"
      "against error, one point per level and guide count, the plan marked), levels.png (the three\n"
      "levels at the nearest sample) and samples.png (all strands beside the plan at every sample).");
  cmd->add_option("--scene", o->scene, "Scene file (JSON); its render.camera keys give the path")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--budget", o->req.budget, "Image error budget, 0..1 (mean luminance difference on the subject)")
      ->check(CLI::Range(1e-6, 0.999999))->capture_default_str();
  cmd->add_option("--samples", o->req.samples, "Camera samples along the run")->check(CLI::Range(1, 50))->capture_default_str();
  cmd->add_option("--regions", o->req.regions, "Head regions (azimuth sectors, front first)")->check(CLI::Range(1, 8))->capture_default_str();
  cmd->add_option("--divisors", o->req.divisors, "Guide counts as the reference count over these (first: 1)")
      ->capture_default_str();
  cmd->callback([o] {
    o->req.scene = read_scene(o->scene);
    const Package package = read_package(o->req.scene.package);
    const PlanResult r =
        plan_levels(o->req, package, [](const std::string& s) { std::fprintf(stderr, "hairsim plan: %s\n", s.c_str()); });
    const std::filesystem::path dir(o->out);
    std::string command = "hairsim plan --scene " + o->scene + " --out " + o->out + " --budget " +
                          std::to_string(o->req.budget) + " --samples " + std::to_string(o->req.samples) +
                          " --regions " + std::to_string(o->req.regions);
    write_files_atomically({{dir / "plan.json", to_json(r, command).dump(2) + "\n"}, {dir / "plan.md", markdown(r)}});
    // The three levels at the nearest sample: each level at the guide count that looks closest to all strands.
    const auto nearest = std::min_element(r.samples.begin(), r.samples.end(),
                                          [](const PlanSample& a, const PlanSample& b) { return a.distance_m < b.distance_m; });
    std::vector<RgbaImage> levels;
    std::vector<std::string> captions;
    for (HairLevel level : {HairLevel::strands, HairLevel::clusters, HairLevel::strips}) {
      size_t best = 0;
      double best_error = 2;
      for (size_t c = 0; c < r.candidates.size(); ++c)
        if (r.candidates[c].level == level && nearest->whole_error[c] < best_error) best = c, best_error = nearest->whole_error[c];
      levels.push_back(nearest->whole_images[best]);
      captions.push_back(label(r.candidates[best]) + (best == 0 ? "" : " err " + percent(best_error)));
    }
    write_file_atomically(dir / "levels.png", png_bytes(grid(levels, captions, 3)));
    std::vector<RgbaImage> pairs;
    captions.clear();
    for (const PlanSample& s : r.samples) {
      char b[96];
      std::snprintf(b, sizeof b, "%.1f m all strands", s.distance_m);
      pairs.push_back(s.reference_image), captions.push_back(b);
      std::snprintf(b, sizeof b, "plan err %.2f%% -%.0f%%", 100 * s.plan_error, 100 * (1 - s.plan_cost_ms / s.reference_cost_ms));
      pairs.push_back(s.plan_image), captions.push_back(b);
    }
    write_file_atomically(dir / "samples.png", png_bytes(grid(pairs, captions, 2)));
    run_plot("lod", {(dir / "plan.json").string(), (dir / "cost_error.png").string()});
    std::fputs(markdown(r).c_str(), stdout);
    std::fprintf(stderr, "hairsim plan: wrote %s (plan.json, plan.md, cost_error.png, levels.png, samples.png)\n",
                 o->out.c_str());
  });
}

}  // namespace hairlod
