#include "scalp_tools/preprocess_command.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "core/error.h"
#include "scalp_tools/builtin_head.h"
#include "scalp_tools/preprocess_options.h"
#include "scalp_tools/quality_report.h"

namespace hairlod {
namespace {

struct Options {
  std::string input = "synthetic";
  std::string out;
  bool report = false;
  PreprocessOptions run;
};

// Errors about the built-in head's temporary file name the head instead.
[[noreturn]] void rethrow_naming(const Error& e, const std::filesystem::path& temp) {
  std::string m = e.what();
  if (const auto at = m.find(temp.string()); at != std::string::npos) m.replace(at, temp.string().size(), kBuiltinHeadName);
  throw Error(m);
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
      "Turn a head mesh into a scalp and a root set: find the head's frame from its shape (or\n"
      "--up/--front), isolate the head (cut below the skull), separate the scalp along a hairline\n"
      "model (or a mask, group or face list), remesh it toward well-proportioned triangles (CGAL),\n"
      "place roots at triangle centres of gravity with recursive subdivision, check the result\n"
      "against human ranges, and write DIR/head.glb + DIR/manifest.json.");
  cmd->add_option("--input", o->input, "Head mesh file, or 'synthetic' for the built-in head")->capture_default_str();
  cmd->add_option("--out", o->out, "Package folder to write (replaced as a whole)")->required();
  add_preprocess_options(*cmd, o->run);
  cmd->add_flag("--report", o->report, "Also write DIR/quality.png: angle histograms, roots seen from the top and back");
  cmd->callback([o] {
    const bool builtin = o->input == "synthetic";
    std::optional<BuiltinHeadFile> head;
    if (builtin) head.emplace();
    const std::filesystem::path input = builtin ? head->path() : std::filesystem::path(o->input);
    const PreprocessRequest req = request_from(o->run, input);
    PackageRun run;
    try {
      run = preprocess_to_package(o->run, req, builtin ? std::filesystem::path(kBuiltinHeadName) : input, o->out,
                                  nlohmann::json::object(), print_stage);
    } catch (const Error& e) {
      if (!builtin) throw;
      rethrow_naming(e, input);
    }
    const nlohmann::json& manifest = run.manifest;
    for (const auto& w : manifest["warnings"]) std::cerr << "warning: " << w.get<std::string>() << "\n";
    print_summary(manifest, o->out);
    if (o->report) {
      write_quality_report(o->out, run.result, manifest["source"]["path"].get<std::string>());
      std::printf("wrote %s/quality.png\n", o->out.c_str());
    }
  });
}

}  // namespace hairlod
