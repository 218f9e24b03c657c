#pragma once
// Where does each integrator break? A map over time step and spring
// stiffness, and accuracy against cost, for one scenario: a few strands
// grown on seeded roots on the top of a 10 cm sphere (the head), released
// under gravity while the head shakes a "no" (about +Y by
// amplitude * sin(2 pi f t)); no scalp collision.
//
// Air friction is 1e-4 N s/m per mass (damping time m / c = 0.125 s), ten
// times HairPhysics' default: at the default the bending-free 80-mass
// chains are chaotic after about 0.5 s (two Verlet references a step-halving
// apart differ by 1-2 mm RMS however small the step), so no trajectory
// error below that could be measured. At 1e-4 halving the reference's step
// quarters the difference (1e-8 m). The damping rate c / m = 8 /s is far
// below every spring frequency 2 sqrt(k / m) >= 565 rad/s, so it does not
// move the explicit stability limits.
//
// A run is stable when all three hold:
//   finite   every position and velocity finite (checked through the total
//            energy) at every watched instant;
//   stretch  max over the run of max_stretch(s) < stretch_limit (10 %);
//   energy   max over the run of total_energy(s) <= E_ref_max + tol, where
//            E_ref_max is the converged reference's maximum over the same
//            run (the head shake injects energy, so the reference is the
//            honest baseline) and tol = energy_tolerance * M g l (M the
//            hair's total mass, l the strand length).
// The state is watched every step, or every watch_s when steps are shorter.
//
// Accuracy: trajectory error at each sample time = RMS over the free
// (non-root) masses of |x - x_ref|; reported per sample and as their mean.
// The reference, per stiffness, is velocity Verlet at
// dt_ref = min(reference_max_dt_s, sqrt(m/k) / 3) (its stability limit is
// about sqrt(m/k)), rounded so that every sample time is a whole number of
// steps; it is checked by a second Verlet run at 1.5 dt_ref (second order:
// that difference is 1.25x the reference's own error).
// Cost: wall-clock seconds inside step() per simulated second, one thread.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/physics/integrators.h"

namespace hairlod {

struct StabilityMethod {
  std::string name;  // e.g. "xpbd_20"
  Integrator integrator = Integrator::paper;
  int xpbd_iterations = 4;
  double ftl_damping = 0.9;  // StepInputs' default
};

struct StabilityParams {
  std::vector<StabilityMethod> methods = {{"paper", Integrator::paper},
                                          {"verlet", Integrator::verlet},
                                          {"implicit_euler", Integrator::implicit_euler},
                                          {"xpbd_4", Integrator::xpbd, 4},
                                          {"xpbd_20", Integrator::xpbd, 20},
                                          {"ftl", Integrator::ftl},
                                          {"ftl_damping_1", Integrator::ftl, 4, 1.0}};
  std::vector<double> dts_s = {1.0 / 1000, 1.0 / 500, 1.0 / 240, 1.0 / 120, 1.0 / 60, 1.0 / 30, 1.0 / 24};
  std::vector<double> stiffnesses_n_per_m = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5};
  int strands = 10, masses = 80;
  double length_m = 0.25, strand_mass_kg = 0.001;
  double head_radius_m = 0.1, cap_min_y = 0.7;  // roots where y / radius >= cap_min_y
  double air_friction_n_s_per_m = 1e-4;          // see above
  double duration_s = 2;
  double shake_deg = 30, shake_hz = 1;
  std::vector<double> sample_times_s = {0.5, 1.0, 1.5, 2.0};  // multiples of every dt (0.5 s is)
  double stretch_limit = 0.1;
  double energy_tolerance = 0.1;    // times M g l
  double watch_s = 1e-3;
  double reference_max_dt_s = 1e-4;
  bool check_reference = true;
  uint32_t seed = 1;                // roots and the strands grown on them
};

struct StabilityRow {
  std::string method;
  double dt_s = 0, stiffness_n_per_m = 0;
  long steps = 0, steps_run = 0;      // planned; run until the end or the first non-finite state
  bool finite = true, stretch_ok = true, energy_ok = true, stable = true;
  std::string verdict;                // "stable", else the first failure of "nan", "stretch", "energy"
  double max_stretch = 0;             // over the run
  double max_energy_j = 0, energy_limit_j = 0;
  std::vector<double> error_m;        // per sample time; NaN once not finite
  double error_mean_m = 0;            // mean of error_m
  double step_seconds = 0;            // wall clock inside step()
  double cost_s_per_sim_s = 0, us_per_step = 0;
};

struct StabilityReference {
  double stiffness_n_per_m = 0, dt_s = 0, check_dt_s = 0;
  double max_stretch = 0, max_energy_j = 0;
  std::vector<double> check_difference_m;  // RMS |x(dt_ref) - x(1.5 dt_ref)| per sample time; empty unchecked
  double seconds = 0;                      // wall clock of the reference (and its check)
};

struct StabilityResult {
  std::vector<StabilityRow> rows;                // method-major, then stiffness, then dt
  std::vector<StabilityReference> references;    // one per stiffness
  double energy_scale_j = 0;                     // M g l
  double seconds = 0;                            // the whole study
};

using StabilityProgress = std::function<void(const std::string&)>;

// Throws Error on an empty grid or a bad parameter.
StabilityResult bench_stability(const StabilityParams& params, const StabilityProgress& progress = {});

}  // namespace hairlod
