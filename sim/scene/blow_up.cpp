#include "sim/scene/blow_up.h"

#include <cmath>
#include <limits>

#include "sim/physics/integrators.h"

namespace hairlod {

std::string BlowUp::message() const {
  char where[200];
  if (std::isfinite(stretch))
    std::snprintf(where, sizeof where, "the simulation blew up at frame %d: strand %d, mass %d is %.1fx its rest length from its parent",
                  frame, strand, mass, stretch);
  else
    std::snprintf(where, sizeof where, "the simulation blew up at frame %d: strand %d, mass %d is not finite", frame, strand, mass);
  return std::string(where) + " (nothing was written); " + cause;
}

std::optional<BlowUp> find_blow_up(const HairState& s, int frame) {
  const size_t n = size_t(s.masses_per_strand);
  double worst = 0;
  size_t at = 0;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (s.is_root(i)) {
      if (!s.x[i].allFinite()) return BlowUp{frame, int(i / n), 0, std::numeric_limits<double>::infinity(), {}};
      continue;
    }
    const double length = (s.x[i] - s.x[i - 1]).norm();
    const double stretch = std::isfinite(length) ? length / s.rest(i) : std::numeric_limits<double>::infinity();
    if (stretch > worst) worst = stretch, at = i;
    if (!std::isfinite(stretch)) break;  // the first mass that is not finite
  }
  if (!(worst > kBlowUpStretch)) return std::nullopt;
  return BlowUp{frame, int(at / n), int(at % n), worst, {}};
}

std::string likely_blow_up_cause(const Scene& scene, const HairState& s) {
  const HairPhysics& p = scene.physics;
  const double dt = scene.time.frame_s / scene.time.substeps, m = s.mass_kg;
  const bool explicit_springs = scene.integrator == Integrator::paper || scene.integrator == Integrator::verlet;
  const double k = explicit_spring_stiffness(p);
  const double spring_limit = explicit_spring_limit_s(p, m);
  const double spring_ratio = explicit_springs ? dt / spring_limit : 0.0;
  const double friction_ratio = p.air_friction_n_s_per_m * dt / m / 2.0;  // explicit damping: c dt / m < 2
  char text[400];
  if (spring_ratio >= 1 && spring_ratio >= friction_ratio) {
    std::snprintf(text, sizeof text,
                  "likely cause: the step %.3g s is %.1fx the %s integrator's spring limit sqrt(m / k) = %.3g s "
                  "(m %.3g kg, k %.3g N/m); use time.substeps >= %d, or the ftl or implicit_euler integrator",
                  dt, spring_ratio, integrator_name(scene.integrator), spring_limit, m, k,
                  explicit_spring_substeps(p, m, scene.time.frame_s));
  } else if (friction_ratio >= 1) {
    std::snprintf(text, sizeof text,
                  "likely cause: the air friction's c dt / m = %.3g is above 2 (explicit damping overshoots); "
                  "use time.substeps >= %d or a smaller physics.air_friction_n_s_per_m", 2 * friction_ratio,
                  int(std::ceil(scene.time.substeps * friction_ratio / 0.8)));
  } else {
    std::snprintf(text, sizeof text,
                  "the step is within the springs' stability limit (%s; step %.3g s against sqrt(m / k) = %.3g s), so "
                  "look at the contact coefficients, the motion's speed or the start; more time.substeps is the first thing to try",
                  explicit_springs ? "explicit" : "an implicit integrator, no spring limit", dt, spring_limit);
  }
  return text;
}

}  // namespace hairlod
