#include "sim/cli/bullet_command.h"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/machine.h"
#include "io/atomic_write.h"
#include "sim/studies/bench_bullet.h"

namespace hairlod {
namespace {

nlohmann::json to_json(const PeerRun& r) {
  return {{"method", r.method}, {"substeps", r.substeps}, {"iterations", r.iterations}, {"frames", r.frames},
          {"ms_per_frame", r.ms_per_frame}, {"max_frame_ms", r.max_frame_ms}, {"most_beneath_scalp", r.most_beneath},
          {"frames_with_beneath", r.frames_with_beneath}, {"entered_around_border", r.entered_around},
          {"entered_after_parent", r.entered_after_parent}, {"entered_through_scalp", r.entered_through},
          {"max_stretch", r.max_stretch}, {"stable", r.stable}};
}

std::string markdown(const BulletResult& b, const BulletParams& p) {
  std::ostringstream out;
  char line[256];
  out << p.strands << " strands x " << p.masses << " masses, " << p.frames << " frames of Table 1's shake, the scalp ("
      << b.collider_triangles
      << " triangles) the collider of both. ms a frame (median, max); masses beneath the scalp at a frame's end (the "
         "most; exact parity test); of the masses that became beneath, how many came in around the scalp's border, "
         "how many through it after a parent beneath it and how many through it on their own (their straight path "
         "from the last frame, head frame); the largest stretch over every frame.\n\n";
  const char* header =
      "| method | substeps | iterations | ms a frame | beneath the scalp | frames with any | "
      "came in around / after parent / through | stretch | stable |\n|---|---|---|---|---|---|---|---|---|\n";
  out << header;
  const auto row = [&](const PeerRun& r) {
    std::snprintf(line, sizeof line, "| %s | %d | %s | %.2f (%.2f) | %d | %lld of %d | %lld / %lld / %lld | %.3g | %s |\n",
                  r.method.c_str(), r.substeps, r.iterations ? std::to_string(r.iterations).c_str() : "-", r.ms_per_frame,
                  r.max_frame_ms, r.most_beneath, r.frames_with_beneath, r.frames, r.entered_around,
                  r.entered_after_parent, r.entered_through,
                  r.max_stretch, r.stable ? "yes" : "no");
    out << line;
  };
  row(b.ours), row(b.bullet);
  std::snprintf(line, sizeof line, "\nSame run: Bullet over ours, %.0fx the time a frame.\n\nThe ladder (stability):\n\n",
                b.bullet.ms_per_frame / b.ours.ms_per_frame);
  out << line << header;
  for (size_t i = 0; i < b.ours_ladder.size(); ++i) row(b.ours_ladder[i]), row(b.bullet_ladder[i]);
  std::snprintf(line, sizeof line, "\nLargest stable time step on the ladder: ours %.4g s, Bullet %.4g s (0: none).\n",
                b.ours_largest_stable_dt_s, b.bullet_largest_stable_dt_s);
  out << line;
  return out.str();
}

}  // namespace

void add_bench_bullet_command(CLI::App& bench) {
  struct Options {
    std::string package, out;
    BulletParams params;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand(
      "bullet",
      "A peer: Bullet's soft-body ropes (btSoftBody) beside ours on Table 1's scene (100 strands x 80 masses,\n"
      "the gentle shake), the package's scalp mesh the collider of both, from the same settled start: ms a\n"
      "frame, masses beneath the scalp, stretch; then both on a ladder of substeps for the largest stable time\n"
      "step. Use Table 1's package (results/scale/bullet_run.sh).\n"
      "Writes DIR/bullet.json and bullet.md.");
  cmd->add_option("--package", o->package, "A scalp_tools preprocess output folder")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--frames", o->params.frames, "Frames a run")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--bullet-substeps", o->params.bullet_substeps, "Bullet's substeps a frame in the main comparison")
      ->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--bullet-iterations", o->params.bullet_iterations, "Bullet's position iterations a substep")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--prism-depth", o->params.prism_depth_m, "Depth of Bullet's convex prism under each collider triangle, m")
      ->check(CLI::Range(1e-5, 1.0))->capture_default_str();
  cmd->add_option("--voxel", o->params.voxel_m, "Voxel of Bullet's sparse signed distance field, m")
      ->check(CLI::Range(1e-5, 1.0))->capture_default_str();
  cmd->add_option("--margin", o->params.margin_m, "Collision margin of Bullet's ropes and prisms, m")
      ->check(CLI::Range(0.0, 0.1))->capture_default_str();
  cmd->add_option("--ladder", o->params.substep_ladder, "Substep counts of the stability ladder")
      ->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->callback([o] {
    const Package pkg = read_package(o->package);
    const BulletResult b = run_bullet_peer(pkg, o->package, o->params,
                                           [](const std::string& s) { std::fprintf(stderr, "bench bullet: %s\n", s.c_str()); });
    nlohmann::json ours = nlohmann::json::array(), bullet = nlohmann::json::array();
    for (const auto& r : b.ours_ladder) ours.push_back(to_json(r));
    for (const auto& r : b.bullet_ladder) bullet.push_back(to_json(r));
    const nlohmann::json j = {{"machine", {{"cpu", cpu_model()}, {"hardware_threads", hardware_threads()}}},
                              {"bullet_version", b.bullet_version},
                              {"strands", o->params.strands}, {"masses", o->params.masses}, {"frames", o->params.frames},
                              {"collider_triangles", b.collider_triangles}, {"ours", to_json(b.ours)}, {"bullet", to_json(b.bullet)},
                              {"ours_ladder", ours}, {"bullet_ladder", bullet},
                              {"ours_largest_stable_dt_s", b.ours_largest_stable_dt_s},
                              {"bullet_largest_stable_dt_s", b.bullet_largest_stable_dt_s}};
    const std::filesystem::path dir(o->out);
    write_files_atomically({{dir / "bullet.json", j.dump(2) + "\n"}, {dir / "bullet.md", markdown(b, o->params)}});
    std::fprintf(stderr, "bench bullet: wrote %s/bullet.json, bullet.md\n", o->out.c_str());
  });
}

}  // namespace hairlod
