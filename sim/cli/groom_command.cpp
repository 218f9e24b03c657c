#include "sim/cli/groom_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/read_groom.h"
#include "sim/scene/bind_groom.h"

namespace hairlod {
namespace {

struct GroomOptions {
  std::string package, groom, units;
  int masses = GroomBinding{}.masses;
  double on_scalp_mm = 1e3 * GroomBinding{}.on_scalp_m, on_head_mm = 1e3 * GroomBinding{}.on_head_m;
  bool drop_off_scalp = false, json = false;
};

// The q-th quantile (0..1) of v, in mm.
double quantile_mm(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return 1e3 * v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))];
}

}  // namespace

nlohmann::json binding_json(const BoundGroom& g) {
  return {{"strands_in_file", g.place.size()}, {"on_scalp", g.on_scalp}, {"on_head", g.on_head}, {"off", g.off},
          {"too_short", g.too_short}, {"dropped", g.dropped}, {"kept", g.source.size()},
          {"root_to_head_mm", {{"median", quantile_mm(g.root_to_head_m, 0.5)}, {"p90", quantile_mm(g.root_to_head_m, 0.9)},
                               {"max", quantile_mm(g.root_to_head_m, 1)}}},
          {"root_to_scalp_mm", {{"median", quantile_mm(g.root_to_scalp_m, 0.5)}, {"max", quantile_mm(g.root_to_scalp_m, 1)}}}};
}

namespace {

void report(const GroomOptions& o) {
  const HairStrands groom = read_groom(o.groom);
  const Package package = read_package(o.package);
  GroomBinding b;
  b.head_from_file = head_from_file_of_package(o.package, o.units);
  b.masses = o.masses, b.on_scalp_m = 1e-3 * o.on_scalp_mm, b.on_head_m = 1e-3 * o.on_head_mm;
  b.drop_off_scalp = o.drop_off_scalp;
  const BoundGroom g = bind_groom(groom, package, b);
  std::vector<double> length;
  for (int k = 0; k < g.state.strands(); ++k) {
    double l = 0;
    for (int m = 1; m < o.masses; ++m) l += g.state.rest(size_t(k * o.masses + m));
    length.push_back(l);
  }
  nlohmann::json j = binding_json(g);
  j["groom"] = o.groom, j["points_in_file"] = groom.points.size(), j["masses_per_strand"] = o.masses;
  j["strand_length_mm"] = {{"min", quantile_mm(length, 0)}, {"median", quantile_mm(length, 0.5)},
                           {"max", quantile_mm(length, 1)}};
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("groom: %s: %zu strands, %zu points, in the package's head frame (its head_from_file%s)\n",
              o.groom.c_str(), groom.size(), groom.points.size(), o.units.empty() ? "" : (", unit " + o.units).c_str());
  std::printf("roots: %d on the scalp (within %.1f mm), %d on the head (within %.1f mm)%s, %d off, %d too short; "
              "%zu kept, each resampled to %d masses\n", g.on_scalp, o.on_scalp_mm, g.on_head, o.on_head_mm,
              o.drop_off_scalp ? " dropped" : " bound to the head", g.off, g.too_short, g.source.size(), o.masses);
  std::printf("root to the head: median %.2f mm, p90 %.2f mm, max %.2f mm; to the scalp: median %.2f mm, max %.2f mm\n",
              j["root_to_head_mm"]["median"].get<double>(), j["root_to_head_mm"]["p90"].get<double>(),
              j["root_to_head_mm"]["max"].get<double>(), j["root_to_scalp_mm"]["median"].get<double>(),
              j["root_to_scalp_mm"]["max"].get<double>());
  std::printf("strand length: min %.1f mm, median %.1f mm, max %.1f mm\n", j["strand_length_mm"]["min"].get<double>(),
              j["strand_length_mm"]["median"].get<double>(), j["strand_length_mm"]["max"].get<double>());
}

}  // namespace

void add_groom_command(CLI::App& app) {
  auto o = std::make_shared<GroomOptions>();
  CLI::App* cmd = app.add_subcommand(
      "groom",
      "Put a groom made elsewhere on a package's head and report where its roots went: read the groom\n"
      "(.hair: Cem Yuksel's HAIR; .data: USC-HairSalon), take it into the head frame with the unit and\n"
      "rotation the package's head was imported with (manifest.json), bind each root to the nearest scalp\n"
      "point, else head point, else drop it, and resample each strand along its curve. A scene simulates it\n"
      "with \"groom\": {\"file\": ...} (`hairsim scene-format`). Bad files: one line, exit 2.");
  cmd->add_option("--package", o->package, "Package folder (scalp_tools preprocess of the groom's head)")->required();
  cmd->add_option("--groom", o->groom, "Groom file: .hair or .data")->required();
  cmd->add_option("--units", o->units, "The groom's unit when it is not its head's (m, cm, mm, in, ...)");
  cmd->add_option("--masses", o->masses, "Masses per strand after resampling")->capture_default_str()->check(CLI::Range(2, 10000));
  cmd->add_option("--on-scalp-mm", o->on_scalp_mm, "A root this near the scalp is bound to it")->capture_default_str();
  cmd->add_option("--on-head-mm", o->on_head_mm, "Else this near the head: bound to the head; farther: dropped")->capture_default_str();
  cmd->add_flag("--drop-off-scalp", o->drop_off_scalp, "Drop the roots bound to the head too");
  cmd->add_flag("--json", o->json, "The report as JSON on stdout");
  cmd->callback([o] { report(*o); });
}

}  // namespace hairlod
