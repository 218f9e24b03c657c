// The stability study on a tiny grid: the explicit limit sqrt(m/k) shows on
// the map, implicit Euler never overflows, follow-the-leader never stretches,
// the Verlet reference is converged, and every row's fields are consistent.
#include "sim/studies/bench_stability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

using namespace hairlod;

namespace {

StabilityParams tiny() {
  StabilityParams p;
  p.methods = {{"paper", Integrator::paper}, {"implicit_euler", Integrator::implicit_euler}, {"ftl", Integrator::ftl}};
  p.dts_s = {1.0 / 1000, 1.0 / 24};
  p.stiffnesses_n_per_m = {1e1, 1e5};
  p.strands = 2;
  p.duration_s = 0.5;
  p.sample_times_s = {0.5};
  return p;
}

// The study on the tiny grid, run once for all tests.
const StabilityResult& tiny_result() {
  static const StabilityResult r = bench_stability(tiny());
  return r;
}

const StabilityRow& row(const StabilityResult& r, const std::string& method, double dt, double k) {
  for (const auto& x : r.rows)
    if (x.method == method && x.dt_s == dt && x.stiffness_n_per_m == k) return x;
  throw std::runtime_error("no row " + method);
}

}  // namespace

TEST(Stability, TinyGridMapsTheExplicitLimit) {
  const StabilityParams p = tiny();
  const StabilityResult& r = tiny_result();
  const double fine = p.dts_s[0], coarse = p.dts_s[1];
  // Explicit (semi-implicit Euler): stable for dt < sqrt(m/k), 1.1e-3 s at
  // k = 10 N/m; 1.1e-5 s at 1e5 N/m, so 1/1000 s overflows there and 1/24 s too.
  const StabilityRow& soft = row(r, "paper", fine, 1e1);
  EXPECT_TRUE(soft.finite);
  EXPECT_TRUE(soft.energy_ok);
  EXPECT_LT(soft.error_mean_m, 1e-3);
  // At 10 N/m the strand's own weight stretches the springs past 10 %: the
  // reference too, so that failure is the model's, not the integrator's.
  const StabilityReference& soft_ref = r.references[0];
  EXPECT_GE(soft_ref.max_stretch, p.stretch_limit);
  EXPECT_NEAR(soft.max_stretch, soft_ref.max_stretch, 0.1 * soft_ref.max_stretch);
  EXPECT_FALSE(row(r, "paper", fine, 1e5).finite);
  EXPECT_EQ(row(r, "paper", fine, 1e5).verdict, "nan");
  EXPECT_FALSE(row(r, "paper", coarse, 1e5).stable);
  // Implicit Euler never overflows, and is stable at 1/1000 s however stiff.
  for (double dt : p.dts_s)
    for (double k : p.stiffnesses_n_per_m) EXPECT_TRUE(row(r, "implicit_euler", dt, k).finite) << dt << ' ' << k;
  const StabilityRow& stiff = row(r, "implicit_euler", fine, 1e5);
  EXPECT_TRUE(stiff.stable) << stiff.verdict;
  EXPECT_LT(stiff.error_mean_m, 0.02);
  // Follow-the-leader holds rest length by construction, at any step.
  for (const auto& x : r.rows) {
    if (x.method == "ftl") {
      EXPECT_LT(x.max_stretch, 1e-9);
    }
  }
}

TEST(Stability, RowsAndReferencesAreConsistent) {
  const StabilityParams p = tiny();
  const StabilityResult& r = tiny_result();
  ASSERT_EQ(r.rows.size(), p.methods.size() * p.dts_s.size() * p.stiffnesses_n_per_m.size());
  ASSERT_EQ(r.references.size(), p.stiffnesses_n_per_m.size());
  const double m = p.strand_mass_kg / p.masses;
  for (const auto& ref : r.references) {
    EXPECT_LE(ref.dt_s, std::sqrt(m / ref.stiffness_n_per_m) / 3 * (1 + 1e-9));
    ASSERT_EQ(ref.check_difference_m.size(), p.sample_times_s.size());
    // Converged: the check run differs by far less than any error reported.
    double smallest = INFINITY;
    for (const auto& x : r.rows)
      if (x.stiffness_n_per_m == ref.stiffness_n_per_m && x.finite) smallest = std::min(smallest, x.error_mean_m);
    EXPECT_LT(ref.check_difference_m[0], 0.05 * smallest) << ref.stiffness_n_per_m;
  }
  EXPECT_NEAR(r.energy_scale_j, p.strands * p.strand_mass_kg * 9.81 * p.length_m, 1e-12);
  size_t i = 0;
  for (const auto& method : p.methods)
    for (size_t ki = 0; ki < p.stiffnesses_n_per_m.size(); ++ki)
      for (double dt : p.dts_s) {
        const StabilityRow& x = r.rows[i++];
        EXPECT_EQ(x.method, method.name);
        EXPECT_EQ(x.dt_s, dt);
        EXPECT_EQ(x.stiffness_n_per_m, p.stiffnesses_n_per_m[ki]);
        EXPECT_EQ(x.steps, std::lround(p.duration_s / dt));
        EXPECT_TRUE(x.finite ? x.steps_run == x.steps : x.steps_run < x.steps + 1);
        EXPECT_GT(x.steps_run, 0);
        EXPECT_GT(x.us_per_step, 0);
        EXPECT_NEAR(x.cost_s_per_sim_s, x.step_seconds / (x.steps_run * dt), 1e-12);
        EXPECT_DOUBLE_EQ(x.energy_limit_j, r.references[ki].max_energy_j + p.energy_tolerance * r.energy_scale_j);
        EXPECT_EQ(x.stable, x.finite && x.stretch_ok && x.energy_ok);
        EXPECT_EQ(x.verdict == "stable", x.stable);
        ASSERT_EQ(x.error_m.size(), p.sample_times_s.size());
        if (x.finite) {
          EXPECT_TRUE(std::isfinite(x.error_mean_m));
          EXPECT_GE(x.error_mean_m, 0);
        } else {
          EXPECT_TRUE(std::isnan(x.error_mean_m));
        }
      }
}

TEST(Stability, BadGridsThrow) {
  StabilityParams p = tiny();
  p.methods.clear();
  EXPECT_THROW(bench_stability(p), Error);
  p = tiny();
  p.dts_s = {0.3};  // 0.5 s is not a whole number of 0.3 s steps
  EXPECT_THROW(bench_stability(p), Error);
  p = tiny();
  p.stiffnesses_n_per_m = {-1};
  EXPECT_THROW(bench_stability(p), Error);
}
