#include "sim/cli/stability_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/machine.h"
#include "io/atomic_write.h"
#include "io/run_plot.h"
#include "sim/studies/bench_stability.h"

namespace hairlod {
namespace {

// JSON has no NaN: null instead.
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

std::string csv(const StabilityResult& r, const StabilityParams& p) {
  std::ostringstream out;
  out.precision(6);
  out << "method,dt_s,stiffness_n_per_m,verdict,stable,finite,stretch_ok,energy_ok,max_stretch,max_energy_j,"
         "energy_limit_j,steps,steps_run,error_mean_m";
  for (double t : p.sample_times_s) out << ",error_t" << t << "_m";
  out << ",cost_s_per_sim_s,us_per_step\n";
  for (const auto& row : r.rows) {
    out << row.method << ',' << row.dt_s << ',' << row.stiffness_n_per_m << ',' << row.verdict << ',' << row.stable << ','
        << row.finite << ',' << row.stretch_ok << ',' << row.energy_ok << ',' << row.max_stretch << ','
        << row.max_energy_j << ',' << row.energy_limit_j << ',' << row.steps << ',' << row.steps_run << ','
        << row.error_mean_m;
    for (double e : row.error_m) out << ',' << e;
    out << ',' << row.cost_s_per_sim_s << ',' << row.us_per_step << '\n';
  }
  return out.str();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Per method: the largest stable dt at each stiffness (null: none), and the
// median microseconds per step over its runs against the paper's (the
// baseline, same run).
nlohmann::json per_method(const StabilityResult& r, const StabilityParams& p) {
  std::vector<double> paper_us;
  for (const auto& row : r.rows)
    if (row.method == "paper") paper_us.push_back(row.us_per_step);
  const double baseline = median(paper_us);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : p.methods) {
    nlohmann::json largest = nlohmann::json::array();
    std::vector<double> us;
    for (double k : p.stiffnesses_n_per_m) {
      double best = 0;
      for (const auto& row : r.rows)
        if (row.method == m.name && row.stiffness_n_per_m == k) {
          if (row.stable) best = std::max(best, row.dt_s);
          us.push_back(row.us_per_step);
        }
      largest.push_back(best > 0 ? nlohmann::json(best) : nlohmann::json(nullptr));
    }
    out.push_back({{"name", m.name}, {"integrator", integrator_name(m.integrator)}, {"xpbd_iterations", m.xpbd_iterations},
                   {"ftl_damping", m.ftl_damping},
                   {"largest_stable_dt_s", largest}, {"median_us_per_step", median(us)},
                   {"cost_vs_paper", baseline > 0 ? number(median(us) / baseline) : nlohmann::json(nullptr)}});
  }
  return out;
}

nlohmann::json summary(const StabilityResult& r, const StabilityParams& p, const std::string& command) {
  nlohmann::json refs = nlohmann::json::array(), rows = nlohmann::json::array();
  for (const auto& ref : r.references) {
    nlohmann::json check = nlohmann::json::array();
    for (double d : ref.check_difference_m) check.push_back(number(d));
    refs.push_back({{"stiffness_n_per_m", ref.stiffness_n_per_m}, {"dt_s", ref.dt_s}, {"check_dt_s", ref.check_dt_s},
                    {"max_stretch", ref.max_stretch}, {"max_energy_j", ref.max_energy_j},
                    {"check_difference_m", check}, {"seconds", ref.seconds}});
  }
  for (const auto& row : r.rows) {
    nlohmann::json err = nlohmann::json::array();
    for (double e : row.error_m) err.push_back(number(e));
    rows.push_back({{"method", row.method}, {"dt_s", row.dt_s}, {"stiffness_n_per_m", row.stiffness_n_per_m},
                    {"verdict", row.verdict}, {"stable", row.stable}, {"finite", row.finite},
                    {"stretch_ok", row.stretch_ok}, {"energy_ok", row.energy_ok}, {"max_stretch", number(row.max_stretch)},
                    {"max_energy_j", number(row.max_energy_j)}, {"energy_limit_j", row.energy_limit_j},
                    {"steps", row.steps}, {"steps_run", row.steps_run}, {"error_m", err},
                    {"error_mean_m", number(row.error_mean_m)}, {"cost_s_per_sim_s", row.cost_s_per_sim_s},
                    {"us_per_step", row.us_per_step}});
  }
  return {{"command", command},
          {"machine", {{"cpu", cpu_model()}, {"hardware_threads", hardware_threads()}, {"threads_used", 1}}},
          {"scenario", {{"strands", p.strands}, {"masses", p.masses}, {"length_m", p.length_m},
                        {"strand_mass_kg", p.strand_mass_kg}, {"head_radius_m", p.head_radius_m},
                        {"air_friction_n_s_per_m", p.air_friction_n_s_per_m},
                        {"duration_s", p.duration_s}, {"shake_deg", p.shake_deg}, {"shake_hz", p.shake_hz},
                        {"seed", p.seed}}},
          {"stretch_limit", p.stretch_limit}, {"energy_tolerance_j", p.energy_tolerance * r.energy_scale_j},
          {"energy_scale_j", r.energy_scale_j}, {"sample_times_s", p.sample_times_s}, {"dts_s", p.dts_s},
          {"stiffnesses_n_per_m", p.stiffnesses_n_per_m}, {"methods", per_method(r, p)}, {"references", refs},
          {"rows", rows}, {"seconds", r.seconds}};
}

// The reduced grid of --quick: two steps, two stiffnesses, 3 strands, 0.5 s.
void make_quick(StabilityParams& p) {
  p.dts_s = {1.0 / 1000, 1.0 / 24};
  p.stiffnesses_n_per_m = {1e1, 1e5};
  p.strands = 3;
  p.duration_s = 0.5;
  p.sample_times_s = {0.5};
}

}  // namespace

void add_bench_stability_command(CLI::App& bench) {
  struct Options {
    std::string out = "results/stability";
    bool quick = false;
    StabilityParams params;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand(
      "stability",
      "Where each integrator breaks: paper, verlet, implicit_euler, xpbd (4 and 20 sweeps), ftl (damping\n"
      "0.9 and 1) over time steps 1/1000..1/24 s and spring stiffness 1..1e5 N/m; stable = finite, stretch\n"
      "< 10 %, energy no higher than a converged Verlet reference's; accuracy (RMS distance to the\n"
      "reference) against cost.\n"
      "Writes DIR/stability.csv, summary.json, map.png, accuracy_vs_cost.png.");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->add_flag("--quick", o->quick, "A reduced grid (2 time steps, 2 stiffnesses, 3 strands, 0.5 s)");
  cmd->add_option("--seed", o->params.seed, "Seed of the roots on the head sphere")->capture_default_str();
  cmd->callback([o] {
    StabilityParams p = o->params;
    if (o->quick) make_quick(p);
    const StabilityResult r = bench_stability(p, [](const std::string& s) { std::fprintf(stderr, "stability: %s\n", s.c_str()); });
    const std::filesystem::path dir(o->out);
    const std::string command = "hairsim bench stability --out " + o->out + (o->quick ? " --quick" : "") + " --seed " +
                                std::to_string(p.seed);
    write_files_atomically({{dir / "stability.csv", csv(r, p)}, {dir / "summary.json", summary(r, p, command).dump(2) + "\n"}});
    run_plot("stability", {(dir / "summary.json").string(), (dir / "map.png").string(),
                           (dir / "accuracy_vs_cost.png").string()});
    std::printf("wrote %s/stability.csv, summary.json, map.png, accuracy_vs_cost.png (%zu runs, %.0f s)\n",
                o->out.c_str(), r.rows.size(), r.seconds);
  });
}

}  // namespace hairlod
