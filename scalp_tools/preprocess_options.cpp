#include "scalp_tools/preprocess_options.h"

#include <cstdio>
#include <iostream>

#include "core/error.h"
#include "scalp_tools/package.h"

namespace hairlod {

void add_preprocess_options(CLI::App& cmd, PreprocessOptions& o) {
  add_frame_options(cmd, o.frame);
  auto* edge = cmd.add_option("--edge-mm", o.edge_mm, "Target scalp edge length in millimetres")
                   ->check(CLI::Range(0.2, 100.0))->capture_default_str();
  cmd.add_option("--scalp-triangles", o.target_faces, "Target scalp triangle count (instead of --edge-mm)")
      ->check(CLI::Range(1LL, 10'000'000LL))->excludes(edge);
  cmd.add_flag("--no-remesh", o.no_remesh, "Keep the separated input triangles (the paper's scalp)");
  cmd.add_option("--remesh-iterations", o.remesh_iterations, "Isotropic remeshing iterations")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd.add_option("--relaxation-steps", o.relaxation_steps, "Tangential relaxation steps per remeshing iteration")
      ->check(CLI::Range(0, 100))->capture_default_str();
  cmd.add_option("--smoothing-iterations", o.smoothing_iterations, "Angle-based smoothing iterations after remeshing")
      ->check(CLI::Range(0, 100))->capture_default_str();
  auto* density = cmd.add_option("--density", o.density, "Roots per cm2 of scalp (human: 150-300)")
                      ->check(CLI::PositiveNumber)->capture_default_str();
  auto* count = cmd.add_option("--roots", o.roots, "Root count (instead of --density)")
                    ->check(CLI::PositiveNumber)->excludes(density);
  cmd.add_option("--level", o.level, "Subdivide every triangle to this level (the paper's way)")
      ->check(CLI::Range(0, 12))->excludes(density)->excludes(count);
  cmd.add_option("--scheme", o.scheme, "Subdivision: centroid (1-to-3, the paper's) or midpoint (1-to-4)")
      ->check(CLI::IsMember({"centroid", "midpoint"}))->capture_default_str();
  cmd.add_flag("--omit-hidden", o.omit_hidden,
                "The paper's trick: no roots low on the head, where long hair from above hides them");
  cmd.add_option("--omit-depth", o.omit_depth,
                  "With --omit-hidden: depth below the crown, in skull-cap breadths, below which roots go")
      ->check(CLI::Range(0.0, 3.0))->capture_default_str();
  auto* mask = cmd.add_option("--mask", o.mask, "Scalp mask image in UV space (white = scalp): PNG, BMP, TGA or PGM/PPM, not JPEG");
  auto* group = cmd.add_option("--scalp-group", o.group, "Scalp = faces of this group or material name")->excludes(mask);
  cmd.add_option("--scalp-face-list", o.face_list, "Scalp = faces listed in this file (indices as inspect counts)")
      ->excludes(mask)->excludes(group);
  cmd.add_option("--format", o.format,
                  "glb (glTF 2.0 binary), gl (head.bin + head_layout.json for glBufferData/glVertexAttribPointer), or both")
      ->check(CLI::IsMember({"glb", "gl", "both"}))->capture_default_str();
  cmd.add_flag("--force", o.force,
                "Write the package even when a plausibility gate fails (scalp area, its share of the head, nose,\n"
                "eyes and ears off the scalp, lowest point against the ears, Hausdorff); failures go to the manifest");
}

PreprocessRequest request_from(const PreprocessOptions& o, const std::filesystem::path& input) {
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

PackageRun preprocess_to_package(const PreprocessOptions& o, const PreprocessRequest& req,
                                 const std::filesystem::path& name, const std::filesystem::path& out,
                                 const nlohmann::json& manifest_extra, const Progress& progress) {
  PackageRun run{preprocess(req, progress), {}};
  const PreprocessResult& result = run.result;
  std::vector<std::string> failed;
  for (const Gate& g : result.gates)
    if (!g.pass) failed.push_back(g.message());
  if (!failed.empty() && !o.force) {
    std::string all;
    for (const auto& f : failed) all += (all.empty() ? "" : "; ") + f;
    fail(name, "implausible scalp, nothing written: " + all + " (--force writes it anyway)");
  }
  nlohmann::json& manifest = run.manifest = manifest_json(req, result);
  manifest["source"]["path"] = name.string();  // as the user named it: no machine's absolute path
  for (const auto& f : failed) manifest["warnings"].push_back("written with --force: " + f);
  manifest.update(manifest_extra);
  write_package(out, result, manifest, {o.format != "gl", o.format != "glb"});
  return run;
}

void print_stage(const std::string& stage, double seconds) {
  std::fprintf(stderr, "preprocess: %-10s %7.3f s\n", stage.c_str(), seconds);
}

}  // namespace hairlod
