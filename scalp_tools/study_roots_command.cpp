#include "scalp_tools/study_roots_command.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "io/atomic_write.h"
#include "io/run_plot.h"
#include "scalp_tools/builtin_head.h"
#include "scalp_tools/study_roots.h"

namespace hairlod {
namespace {

std::string csv(const StudyResult& r) {
  std::ostringstream out;
  out << "head,scalp,method,level,count,nn_cv,clark_evans,min_dist_ratio,mean_nn_m,seconds\n";
  for (const auto& row : r.rows)
    out << row.head << ',' << row.scalp << ',' << row.method << ',' << row.level << ',' << row.count << ','
        << row.u.nn_cv << ',' << row.u.clark_evans << ',' << row.u.min_dist_ratio << ',' << row.u.mean_nn_m << ','
        << row.seconds << '\n';
  return out.str();
}

nlohmann::json summary(const StudyResult& r, const std::string& command) {
  nlohmann::json heads = nlohmann::json::array(), rows = nlohmann::json::array();
  for (const auto& h : r.heads)
    heads.push_back({{"name", h.name}, {"area_m2", h.area_m2},
                     {"input", {{"faces", h.input_faces}, {"min_angle_deg_min", h.input_min_angle_min},
                                {"min_angle_deg_median", h.input_min_angle_median}}},
                     {"remeshed", {{"faces", h.remeshed_faces}, {"min_angle_deg_min", h.remeshed_min_angle_min},
                                   {"min_angle_deg_median", h.remeshed_min_angle_median}}}});
  for (const auto& row : r.rows)
    rows.push_back({{"head", row.head}, {"scalp", row.scalp}, {"method", row.method}, {"level", row.level},
                    {"count", row.count}, {"nn_cv", row.u.nn_cv}, {"clark_evans", row.u.clark_evans},
                    {"min_dist_ratio", row.u.min_dist_ratio}, {"seconds", row.seconds}});
  return {{"command", command}, {"heads", heads}, {"rows", rows}};
}

}  // namespace

void add_study_roots_command(CLI::App& app) {
  struct Options {
    std::string out;
    std::string scan = std::string(HAIRLOD_ASSETS_DEFAULT) + "/heads/lee_perry_smith.obj";
    StudyParams params;
    int synthetic_subdivisions = 4;
  };
  auto o = std::make_shared<Options>();
  if (const char* env = std::getenv("HAIRLOD_ASSETS")) o->scan = std::string(env) + "/heads/lee_perry_smith.obj";
  CLI::App* cmd = app.add_subcommand(
      "study-roots",
      "Does remeshing stop roots stacking? Root-set uniformity (nearest-neighbour CV, Clark-Evans,\n"
      "min-distance ratio) on the input's scalp triangles and on a remeshed scalp of the same\n"
      "triangle count, centroid and midpoint subdivision, levels 1..N, beside uniform-random and\n"
      "Poisson-disk baselines. Writes DIR/roots_uniformity.csv, summary.json, uniformity.png.");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--scan", o->scan, "The scan (Lee Perry-Smith)")->capture_default_str();
  cmd->add_option("--max-level", o->params.max_level, "Deepest subdivision level")->check(CLI::Range(1, 7))->capture_default_str();
  cmd->add_option("--max-baseline-count", o->params.max_baseline_count, "Largest count the baselines are made for")
      ->capture_default_str();
  cmd->add_option("--synthetic-subdivisions", o->synthetic_subdivisions, "Synthetic head resolution (20*4^n faces)")
      ->check(CLI::Range(2, 6))->capture_default_str();
  cmd->add_option("--seed", o->params.seed, "Seed of the random baselines")->capture_default_str();
  cmd->callback([o] {
    SyntheticHeadParams sp;
    sp.subdivisions = o->synthetic_subdivisions;
    const BuiltinHeadFile synthetic(sp);
    const StudyResult r = study_roots({{"scan", o->scan}, {"synthetic", synthetic.path()}}, o->params,
                                      [](const std::string& s) { std::fprintf(stderr, "study-roots: %s\n", s.c_str()); });
    const std::filesystem::path dir(o->out);
    std::ostringstream command;
    command << "scalp_tools study-roots --out " << o->out << " --max-level " << o->params.max_level
            << " --synthetic-subdivisions " << o->synthetic_subdivisions << " --seed " << o->params.seed;
    write_files_atomically({{dir / "roots_uniformity.csv", csv(r)}, {dir / "summary.json", summary(r, command.str()).dump(2) + "\n"}});
    run_plot("roots-study", {(dir / "summary.json").string(), (dir / "uniformity.png").string()});
    std::printf("wrote %s/roots_uniformity.csv, summary.json, uniformity.png (%zu rows)\n", o->out.c_str(), r.rows.size());
  });
}

}  // namespace hairlod
