#pragma once
// The options of a preprocess run, shared by `preprocess` (one head) and
// `batch` (many): declared once, registered on either command, turned into a
// PreprocessRequest, and one head run to a package (gates checked first).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "scalp_tools/frame_options.h"
#include "scalp_tools/preprocess.h"

namespace hairlod {

struct PreprocessOptions {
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
  bool force = false;
  std::string format = "glb";
};

void add_preprocess_options(CLI::App& cmd, PreprocessOptions& o);

PreprocessRequest request_from(const PreprocessOptions& o, const std::filesystem::path& input);

struct PackageRun {
  PreprocessResult result;
  nlohmann::json manifest;  // as written
};

// Preprocesses `req`, checks the plausibility gates (Error naming `name` and
// every failure unless o.force), and writes the package to `out`: the
// manifest's source path is `name`, and `manifest_extra`'s keys are added.
PackageRun preprocess_to_package(const PreprocessOptions& o, const PreprocessRequest& req,
                                 const std::filesystem::path& name, const std::filesystem::path& out,
                                 const nlohmann::json& manifest_extra = nlohmann::json::object(),
                                 const Progress& progress = {});

// One line per stage on stderr, as `preprocess` prints them.
void print_stage(const std::string& stage, double seconds);

}  // namespace hairlod
