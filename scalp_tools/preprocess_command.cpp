#include "scalp_tools/preprocess_command.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "core/error.h"
#include "scalp_tools/builtin_head.h"
#include "scalp_tools/frame_options.h"
#include "scalp_tools/package.h"
#include "scalp_tools/quality_report.h"

namespace hairlod {
namespace {

struct Options {
  std::string input = "synthetic";
  std::string out;
  FrameOptions frame;
  double edge_mm = RemeshParams{}.target_edge_m * 1e3;
  long long target_faces = 0;
  bool no_remesh = false;
  int remesh_iterations = RemeshParams{}.iterations;
  int relaxation_steps = RemeshParams{}.relaxation_steps;
  int smoothing_iterations = RemeshParams{}.angle_smoothing_iterations;
  double density = RootParams{}.density_per_cm2;
  long long roots = 0;
  int level = -1;
  std::string scheme = "midpoint";
  bool omit_hidden = false;
  double omit_depth = 0.9;
  std::string mask, group, face_list;
  bool report = false;
  bool force = false;
  std::string format = "glb";
};

// Errors about the built-in head's temporary file name the head instead.
[[noreturn]] void rethrow_naming(const Error& e, const std::filesystem::path& temp) {
  std::string m = e.what();
  if (const auto at = m.find(temp.string()); at != std::string::npos) m.replace(at, temp.string().size(), kBuiltinHeadName);
  throw Error(m);
}

PreprocessRequest request_from(const Options& o, const std::filesystem::path& input) {
  PreprocessRequest r;
  r.import = import_request(input.string(), o.frame);
  r.remesh_enabled = !o.no_remesh;
  r.remesh.target_edge_m = o.edge_mm * 1e-3;
  r.remesh.iterations = o.remesh_iterations;
  r.remesh.relaxation_steps = o.relaxation_steps;
  r.remesh.angle_smoothing_iterations = o.smoothing_iterations;
  if (o.target_faces > 0) r.remesh.target_faces = o.target_faces;
  r.roots.scheme = o.scheme == "centroid" ? Subdivision::centroid : Subdivision::midpoint;
  r.roots.density_per_cm2 = o.density;
  if (o.roots > 0) r.roots.count = o.roots;
  if (o.level >= 0) r.roots.uniform_level = o.level;
  if (o.omit_hidden) r.omit_hidden_depth = o.omit_depth;
  if (!o.mask.empty()) r.scalp_override.mask = o.mask;
  if (!o.group.empty()) r.scalp_override.group = o.group;
  if (!o.face_list.empty()) r.scalp_override.faces = o.face_list;
  return r;
}

void print_summary(const nlohmann::json& m, const std::string& out) {
  const auto& s = m["scalp"];
  const auto& r = m["roots"];
  std::printf("scalp: %d faces, %.0f cm2, %d boundary loop(s), min angle %.1f deg (p5 %.1f, median %.1f), "
              "input min angle %.1f deg, Hausdorff %.3f mm\n",
              s["faces"].get<int>(), s["area_m2"].get<double>() * 1e4, s["boundary_loops"].get<int>(),
              s["min_angle_deg"]["min"].get<double>(), s["min_angle_deg"]["p5"].get<double>(),
              s["min_angle_deg"]["median"].get<double>(), s["input_min_angle_deg"]["min"].get<double>(),
              s["hausdorff_m"].get<double>() * 1e3);
  std::printf("roots: %d (%s, levels %d-%d), %.1f /cm2, NN CV %.3f, Clark-Evans %.3f, min-distance ratio %.3f\n",
              r["count"].get<int>(), r["scheme"].get<std::string>().c_str(), r["levels"]["min"].get<int>(),
              r["levels"]["max"].get<int>(), r["density_per_cm2"].get<double>(), r["nn_cv"].get<double>(),
              r["clark_evans"].get<double>(), r["min_dist_ratio"].get<double>());
  std::printf("wrote the package and manifest.json to %s in %.2f s\n", out.c_str(), m["timings_s"]["total"].get<double>());
}

}  // namespace

void add_preprocess_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "preprocess",
      "Turn a head mesh into a scalp and a root set: isolate the head (cut below the skull),\n"
      "separate the scalp along a hairline model (or a mask, group or face list), remesh it\n"
      "toward well-proportioned triangles (CGAL), place roots at triangle centres of gravity with\n"
      "recursive subdivision, and write DIR/head.glb + DIR/manifest.json.");
  cmd->add_option("--input", o->input, "Head mesh file, or 'synthetic' for the built-in head")->capture_default_str();
  cmd->add_option("--out", o->out, "Package folder to write (replaced as a whole)")->required();
  add_frame_options(*cmd, o->frame);
  auto* edge = cmd->add_option("--edge-mm", o->edge_mm, "Target scalp edge length in millimetres")
                   ->check(CLI::Range(0.2, 100.0))->capture_default_str();
  cmd->add_option("--scalp-triangles", o->target_faces, "Target scalp triangle count (instead of --edge-mm)")
      ->check(CLI::Range(1LL, 10'000'000LL))->excludes(edge);
  cmd->add_flag("--no-remesh", o->no_remesh, "Keep the separated input triangles (the paper's scalp)");
  cmd->add_option("--remesh-iterations", o->remesh_iterations, "Isotropic remeshing iterations")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--relaxation-steps", o->relaxation_steps, "Tangential relaxation steps per remeshing iteration")
      ->check(CLI::Range(0, 100))->capture_default_str();
  cmd->add_option("--smoothing-iterations", o->smoothing_iterations, "Angle-based smoothing iterations after remeshing")
      ->check(CLI::Range(0, 100))->capture_default_str();
  auto* density = cmd->add_option("--density", o->density, "Roots per cm2 of scalp (human: 150-300)")
                      ->check(CLI::PositiveNumber)->capture_default_str();
  auto* count = cmd->add_option("--roots", o->roots, "Root count (instead of --density)")
                    ->check(CLI::PositiveNumber)->excludes(density);
  cmd->add_option("--level", o->level, "Subdivide every triangle to this level (the paper's way)")
      ->check(CLI::Range(0, 12))->excludes(density)->excludes(count);
  cmd->add_option("--scheme", o->scheme, "Subdivision: centroid (1-to-3, the paper's) or midpoint (1-to-4)")
      ->check(CLI::IsMember({"centroid", "midpoint"}))->capture_default_str();
  cmd->add_flag("--omit-hidden", o->omit_hidden,
                "The paper's trick: no roots low on the head, where long hair from above hides them");
  cmd->add_option("--omit-depth", o->omit_depth,
                  "With --omit-hidden: depth below the crown, in skull-cap breadths, below which roots go")
      ->check(CLI::Range(0.0, 3.0))->capture_default_str();
  auto* mask = cmd->add_option("--mask", o->mask, "Scalp mask image in UV space (white = scalp)");
  auto* group = cmd->add_option("--scalp-group", o->group, "Scalp = faces of this group or material name")->excludes(mask);
  cmd->add_option("--scalp-face-list", o->face_list, "Scalp = faces listed in this file (indices as inspect counts)")
      ->excludes(mask)->excludes(group);
  cmd->add_option("--format", o->format,
                  "glb (glTF 2.0 binary), gl (head.bin + head_layout.json for glBufferData/glVertexAttribPointer), or both")
      ->check(CLI::IsMember({"glb", "gl", "both"}))->capture_default_str();
  cmd->add_flag("--force", o->force,
                "Write the package even when a plausibility gate fails (scalp area, its share of the head, nose,\n"
                "eyes and ears off the scalp, lowest point against the ears, Hausdorff); failures go to the manifest");
  cmd->add_flag("--report", o->report, "Also write DIR/quality.png: angle histograms, roots seen from the top and back");
  cmd->callback([o] {
    const bool builtin = o->input == "synthetic";
    std::optional<BuiltinHeadFile> head;
    if (builtin) head.emplace();
    const std::filesystem::path input = builtin ? head->path() : std::filesystem::path(o->input);
    const PreprocessRequest req = request_from(*o, input);
    PreprocessResult result;
    try {
      result = preprocess(req, [](const std::string& stage, double s) {
        std::fprintf(stderr, "preprocess: %-10s %7.3f s\n", stage.c_str(), s);
      });
    } catch (const Error& e) {
      if (!builtin) throw;
      rethrow_naming(e, input);
    }
    std::vector<std::string> failed;
    for (const Gate& g : result.gates)
      if (!g.pass) failed.push_back(g.message());
    if (!failed.empty() && !o->force) {
      std::string all;
      for (const auto& f : failed) all += (all.empty() ? "" : "; ") + f;
      fail(builtin ? std::filesystem::path(kBuiltinHeadName) : input,
           "implausible scalp, nothing written: " + all + " (--force writes it anyway)");
    }
    nlohmann::json manifest = manifest_json(req, result);
    for (const auto& f : failed) manifest["warnings"].push_back("written with --force: " + f);
    if (builtin) manifest["source"]["path"] = kBuiltinHeadName;
    write_package(o->out, result, manifest, {o->format != "gl", o->format != "glb"});
    for (const auto& w : result.imported.report.warnings) std::cerr << "warning: " << w << "\n";
    for (const auto& f : failed) std::cerr << "warning: written with --force: " << f << "\n";
    print_summary(manifest, o->out);
    if (o->report) {
      write_quality_report(o->out, result, manifest["source"]["path"].get<std::string>());
      std::printf("wrote %s/quality.png\n", o->out.c_str());
    }
  });
}

}  // namespace hairlod
