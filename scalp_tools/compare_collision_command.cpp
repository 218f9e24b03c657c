#include "scalp_tools/compare_collision_command.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "gl/read_package.h"
#include "io/atomic_write.h"
#include "io/run_plot.h"
#include "scalp_tools/collision_study.h"

namespace hairlod {
namespace {

nlohmann::json row_json(const StudyRow& r) {
  return {{"family", r.family}, {"name", r.name}, {"query_set", r.query_set}, {"exact", r.exact}, {"paper", r.paper},
          {"tp", r.tp}, {"fp", r.fp}, {"fn", r.fn}, {"tn", r.tn}, {"outside_band", r.outside_band},
          {"queries_per_s", r.queries_per_s}, {"max_error_m", r.max_error_m}, {"mean_error_m", r.mean_error_m},
          {"build_s", r.build_s}};
}

std::string csv(const CollisionStudy& s) {
  std::ostringstream out;
  out << "family,method,query_set,exact,paper,referee,tp,fp,fn,tn,outside_band,queries_per_s,max_error_m,mean_error_m,build_s\n";
  auto rows = [&](const std::vector<StudyRow>& v, const char* referee) {
    for (const StudyRow& r : v)
      out << r.family << ',' << r.name << ',' << r.query_set << ',' << r.exact << ',' << r.paper << ',' << referee << ','
          << r.tp << ',' << r.fp << ',' << r.fn << ',' << r.tn << ',' << r.outside_band << ',' << r.queries_per_s << ','
          << r.max_error_m << ',' << r.mean_error_m << ',' << r.build_s << '\n';
  };
  rows(s.methods, "exact_cgal");
  rows(s.fcl, "exact_cgal");
  return out.str();
}

}  // namespace

void add_compare_collision_command(CLI::App& app) {
  struct Options {
    std::string package, out;
    CollisionStudyParams params;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "compare-collision",
      "Collision methods against the exact CGAL referee on a package's scalp: the paper's tests\n"
      "(exhaustive, binary search, rough rectangles, strand boxes), ours (BVH, SDF grid, swept,\n"
      "uniform grid) and FCL/libccd, on seeded query sets (uniform, near the surface, on edges and\n"
      "vertices, grazing, parallel, zero-length, zero-extent, all offset by 10 km too). Writes\n"
      "DIR/accuracy.csv, summary.json, disagreements.jsonl, speed_vs_accuracy.png, tunnelling.png.");
  cmd->add_option("--package", o->package, "A folder written by scalp_tools preprocess")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--points", o->params.points_per_set, "Points per point-scalp query set")->check(CLI::Range(10, 10'000'000))->capture_default_str();
  cmd->add_option("--segments", o->params.segments_per_set, "Queries per segment set")->check(CLI::Range(10, 10'000'000))->capture_default_str();
  cmd->add_option("--masses", o->params.masses_per_speed, "Masses fired per speed (tunnelling)")->check(CLI::Range(10, 10'000'000))->capture_default_str();
  cmd->add_option("--thickness-mm", o->params.shell.thickness_m, "Shell depth behind the scalp that counts as a hit (mm)")
      ->transform([](std::string s) { return std::to_string(std::stod(s) * 1e-3); })->default_str("2");
  cmd->add_option("--tolerance-mm", o->params.shell.tolerance_m, "Shell height in front of the scalp that counts as a hit (mm)")
      ->transform([](std::string s) { return std::to_string(std::stod(s) * 1e-3); })->default_str("0.1");
  cmd->add_option("--min-timing-s", o->params.min_timing_s, "Each method's timing loop runs at least this long")->check(CLI::Range(0.0, 60.0))->capture_default_str();
  cmd->add_option("--seed", o->params.seed, "Seed of every query set")->capture_default_str();
  cmd->callback([o] {
    const std::filesystem::path dir(o->out);
    const TriMesh scalp = read_package(o->package).scalp;
    std::fprintf(stderr, "compare-collision: scalp of %zu triangles from %s\n", scalp.faces.size(), o->package.c_str());
    const auto start = std::chrono::steady_clock::now();
    const CollisionStudy s = run_collision_study(scalp, o->params, [&](const std::string& what) {
      std::fprintf(stderr, "compare-collision: [%5.1f s] %s\n",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), what.c_str());
    });
    nlohmann::json methods = nlohmann::json::array(), fcl = nlohmann::json::array(), tunnel = nlohmann::json::array();
    for (const auto& r : s.methods) methods.push_back(row_json(r));
    for (const auto& r : s.fcl) fcl.push_back(row_json(r));
    for (const auto& t : s.tunnelling)
      tunnel.push_back({{"method", t.method}, {"speed_mps", t.speed_mps}, {"masses", t.masses}, {"crossed", t.crossed},
                        {"tunnelled", t.tunnelled}, {"tunnelled_fraction", t.tunnelled_fraction()}});
    std::ostringstream command;
    command << "scalp_tools compare-collision --package " << o->package << " --out " << o->out << " --points "
            << o->params.points_per_set << " --segments " << o->params.segments_per_set << " --masses "
            << o->params.masses_per_speed << " --seed " << o->params.seed;
    const nlohmann::json summary = {
        {"command", command.str()}, {"referee", "exact CGAL (Epeck): shell predicate, do_intersect, squared_distance"},
        {"scalp_faces", s.scalp_faces}, {"band", {{"relative", s.band_relative},
        {"meaning", "a disagreement is within the band when the exact answer flips if the query moves by eps = relative * max(1, |coordinate|) along an axis"}}},
        {"shell", {{"thickness_m", o->params.shell.thickness_m}, {"tolerance_m", o->params.shell.tolerance_m}}},
        {"dt_s", o->params.dt_s}, {"methods", methods}, {"fcl", fcl}, {"tunnelling", tunnel}};
    std::string jsonl;
    for (const auto& d : s.disagreements) jsonl += d.dump() + "\n";
    write_files_atomically({{dir / "accuracy.csv", csv(s)}, {dir / "summary.json", summary.dump(2) + "\n"},
                            {dir / "disagreements.jsonl", jsonl}});
    run_plot("collision", {(dir / "summary.json").string(), (dir / "speed_vs_accuracy.png").string(),
                           (dir / "tunnelling.png").string()});
    std::fprintf(stderr, "compare-collision: wrote %s (accuracy.csv, summary.json, %zu disagreements, charts)\n",
                 o->out.c_str(), s.disagreements.size());
  });
}

}  // namespace hairlod
