#include "sim/studies/bench_stability.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "core/error.h"
#include "sim/physics/forces.h"
#include "sim/scene/grow_skeletons.h"
#include "sim/scene/head_motion.h"
#include "sim/scene/stepper.h"

namespace hairlod {
namespace {

using Clock = std::chrono::steady_clock;
using Positions = std::vector<Eigen::Vector3d>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Roots uniform in area on the cap y >= cap_min_y * r of the head sphere
// (Archimedes: uniform area <=> y uniform), normals radial.
PackageRoots cap_roots(const StabilityParams& p) {
  std::mt19937 rng(p.seed);
  std::uniform_real_distribution<double> height(p.cap_min_y, 1.0), azimuth(0, 2 * M_PI);
  PackageRoots r;
  for (int i = 0; i < p.strands; ++i) {
    const double y = height(rng), a = azimuth(rng), rho = std::sqrt(1 - y * y);
    const Eigen::Vector3d n(rho * std::cos(a), y, rho * std::sin(a));
    r.position.push_back(p.head_radius_m * n), r.normal.push_back(n), r.face.push_back(i);
  }
  return r;
}

// The head's "no" shake, as a scene's shake preset.
MotionSpec shake(const StabilityParams& p) {
  MotionSpec m;
  m.preset = MotionPreset::shake, m.amplitude_deg = p.shake_deg, m.frequency_hz = p.shake_hz;
  return m;
}

// Whole steps of dt to reach t; throws when t is not (close to) a multiple.
long steps_to(double t, double dt) {
  const long n = std::lround(t / dt);
  if (std::abs(double(n) * dt - t) > 1e-6 * dt) {
    char what[120];
    std::snprintf(what, sizeof what, "stability: %g s is not a whole number of time steps of %g s", t, dt);
    throw Error(what);
  }
  return n;
}

struct Run {
  bool finite = true;
  long steps = 0, steps_run = 0;
  double max_stretch = 0, max_energy_j = -std::numeric_limits<double>::infinity();
  std::vector<Positions> samples;  // at params.sample_times_s reached while finite
  double step_seconds = 0;
};

// One scenario run: grow, step to duration_s, watch and sample.
Run simulate(const StabilityMethod& method, double dt, double k, const StabilityParams& p) {
  GrowParams g;
  g.strands = p.strands, g.masses = p.masses, g.length_m = p.length_m, g.strand_mass_kg = p.strand_mass_kg, g.seed = p.seed;
  HairState s = grow_skeletons(cap_roots(p), g);
  HairPhysics physics;
  physics.stiffness_n_per_m = k;
  physics.air_friction_n_s_per_m = p.air_friction_n_s_per_m;
  StepperSetup setup;
  setup.integrator = method.integrator;
  setup.in.physics = &physics, setup.in.dt = dt;
  setup.in.xpbd_iterations = method.xpbd_iterations, setup.in.ftl_damping = method.ftl_damping;
  const MotionSpec motion = shake(p);
  Stepper stepper(setup, [&motion](double t) { return world_from_head(motion, t); });
  Run r;
  r.steps = steps_to(p.duration_s, dt);
  std::vector<long> sample_steps;
  for (double t : p.sample_times_s) sample_steps.push_back(steps_to(t, dt));
  const long watch_every = std::max(1L, std::lround(p.watch_s / dt));
  size_t next_sample = 0;
  for (long i = 0; i < r.steps; ++i) {
    const auto t0 = Clock::now();
    stepper.substep(s);
    r.step_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    r.steps_run = i + 1;
    if ((i + 1) % watch_every == 0 || i + 1 == r.steps) {
      const double e = total_energy(s, physics);
      if (!std::isfinite(e)) {
        r.finite = false;
        break;
      }
      r.max_energy_j = std::max(r.max_energy_j, e);
      r.max_stretch = std::max(r.max_stretch, max_stretch(s));
    }
    if (next_sample < sample_steps.size() && i + 1 == sample_steps[next_sample]) {
      r.samples.push_back(s.x);
      ++next_sample;
    }
  }
  return r;
}

// RMS over the free (non-root) masses of |a - b|.
double rms_distance(const Positions& a, const Positions& b, int masses_per_strand) {
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (i % size_t(masses_per_strand) == 0) continue;
    sum += (a[i] - b[i]).squaredNorm();
    ++count;
  }
  return std::sqrt(sum / double(count));
}

std::vector<double> sample_errors(const Run& run, const Run& ref, const StabilityParams& p) {
  std::vector<double> e(p.sample_times_s.size(), kNaN);
  for (size_t j = 0; j < run.samples.size() && j < ref.samples.size(); ++j)
    e[j] = rms_distance(run.samples[j], ref.samples[j], p.masses);
  return e;
}

// The converged reference for stiffness k: Verlet at a step under a third
// of its stability limit sqrt(m/k), a whole fraction of the first sample
// time; and its check at about 1.5 times that step.
Run reference_run(double k, const StabilityParams& p, StabilityReference& info) {
  const double m = p.strand_mass_kg / p.masses, base = p.sample_times_s.front();
  const double target = std::min(p.reference_max_dt_s, std::sqrt(m / k) / 3);
  const long per_base = long(std::ceil(base / target - 1e-9));
  const StabilityMethod verlet{"verlet", Integrator::verlet};
  const auto t0 = Clock::now();
  info.stiffness_n_per_m = k;
  info.dt_s = base / double(per_base);
  Run ref = simulate(verlet, info.dt_s, k, p);
  if (!ref.finite || ref.samples.size() != p.sample_times_s.size())
    throw Error("stability: the Verlet reference diverged at k = " + std::to_string(k) + " N/m");
  info.max_stretch = ref.max_stretch, info.max_energy_j = ref.max_energy_j;
  if (p.check_reference) {
    info.check_dt_s = base / double(std::max(1L, std::lround(double(per_base) / 1.5)));
    info.check_difference_m = sample_errors(simulate(verlet, info.check_dt_s, k, p), ref, p);
  }
  info.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return ref;
}

StabilityRow judge(const StabilityMethod& method, double dt, double k, const Run& run, const Run& ref,
                   const StabilityReference& info, double energy_tol_j, const StabilityParams& p) {
  StabilityRow row;
  row.method = method.name, row.dt_s = dt, row.stiffness_n_per_m = k;
  row.steps = run.steps, row.steps_run = run.steps_run;
  row.finite = run.finite;
  row.max_stretch = run.max_stretch, row.max_energy_j = run.max_energy_j;
  row.energy_limit_j = info.max_energy_j + energy_tol_j;
  row.stretch_ok = run.finite && run.max_stretch < p.stretch_limit;
  row.energy_ok = run.finite && run.max_energy_j <= row.energy_limit_j;
  row.stable = row.finite && row.stretch_ok && row.energy_ok;
  row.verdict = !row.finite ? "nan" : !row.stretch_ok ? "stretch" : !row.energy_ok ? "energy" : "stable";
  row.error_m = sample_errors(run, ref, p);
  row.error_mean_m = 0;
  for (double e : row.error_m) row.error_mean_m += e / double(row.error_m.size());
  row.step_seconds = run.step_seconds;
  row.cost_s_per_sim_s = run.step_seconds / (double(run.steps_run) * dt);
  row.us_per_step = 1e6 * run.step_seconds / double(run.steps_run);
  return row;
}

void check(const StabilityParams& p) {
  if (p.methods.empty() || p.dts_s.empty() || p.stiffnesses_n_per_m.empty() || p.sample_times_s.empty())
    throw Error("stability: empty grid (methods, time steps, stiffnesses and sample times are needed)");
  for (size_t i = 0; i < p.sample_times_s.size(); ++i)
    if (!(p.sample_times_s[i] > (i ? p.sample_times_s[i - 1] : 0.0) && p.sample_times_s[i] <= p.duration_s))
      throw Error("stability: sample times must increase within (0, duration]");
  for (double dt : p.dts_s) {
    if (!(dt > 0)) throw Error("stability: time steps must be positive");
    steps_to(p.duration_s, dt);
    for (double t : p.sample_times_s) steps_to(t, dt);
  }
  for (double k : p.stiffnesses_n_per_m)
    if (!(k > 0)) throw Error("stability: stiffnesses must be positive");
}

}  // namespace

StabilityResult bench_stability(const StabilityParams& p, const StabilityProgress& progress) {
  check(p);
  const auto t0 = Clock::now();
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  StabilityResult result;
  result.energy_scale_j = p.strands * p.strand_mass_kg * HairPhysics{}.gravity_mps2 * p.length_m;
  std::vector<Run> refs;
  char line[200];
  for (double k : p.stiffnesses_n_per_m) {
    result.references.emplace_back();
    refs.push_back(reference_run(k, p, result.references.back()));
    const StabilityReference& r = result.references.back();
    std::snprintf(line, sizeof line, "reference k = %g N/m: Verlet dt %.3g s, stretch %.1f %%, check %.3g mm, %.1f s", k,
                  r.dt_s, 100 * r.max_stretch, r.check_difference_m.empty() ? kNaN : 1e3 * r.check_difference_m.back(),
                  r.seconds);
    say(line);
  }
  for (const auto& method : p.methods)
    for (size_t ki = 0; ki < p.stiffnesses_n_per_m.size(); ++ki) {
      const double k = p.stiffnesses_n_per_m[ki];
      std::string verdicts;
      for (double dt : p.dts_s) {
        const Run run = simulate(method, dt, k, p);
        result.rows.push_back(judge(method, dt, k, run, refs[ki], result.references[ki],
                                    p.energy_tolerance * result.energy_scale_j, p));
        verdicts += " " + result.rows.back().verdict;
      }
      std::snprintf(line, sizeof line, "%s k = %g N/m:", method.name.c_str(), k);
      say(line + verdicts);
    }
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace hairlod
