#include "sim/physics/hair_support.h"

#include <algorithm>

namespace hairlod {

void support_hair(HairState& s, const StepInputs& in, const std::vector<ClosePair>& pairs, double tolerance_m,
                  int sweeps, const StepScratch* last_step) {
  const Eigen::Vector3d g_dt(0, -in.physics->gravity_mps2 * in.dt, 0);
  for (size_t i = 0; i < s.v.size(); ++i)
    if (!s.is_root(i)) s.v[i] += g_dt;
  // A mass the last step found on the scalp (a nonzero contact normal) loses its speed into it, and
  // gives no further: the head holds it.
  const bool contacts = last_step && last_step->contact_normal.size() == s.x.size();
  const auto held = [&](size_t i) { return contacts && last_step->contact_normal[i].squaredNorm() > 0; };
  for (size_t i = 0; i < s.x.size(); ++i)
    if (!s.is_root(i) && held(i)) {
      const Eigen::Vector3d& n = last_step->contact_normal[i];
      s.v[i] -= std::min(0.0, s.v[i].dot(n)) * n;
    }
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (const ClosePair& p : pairs) {
      const size_t i = size_t(p.i), j = size_t(p.j);
      // A root, or a mass on the scalp, does not give (the head holds it).
      const double wi = s.is_root(i) || held(i) ? 0 : 1, wj = s.is_root(j) || held(j) ? 0 : 1;
      if (wi + wj == 0) continue;
      const Eigen::Vector3d d = s.x[j] - s.x[i];
      const double len = d.norm();
      if (len == 0) continue;
      const Eigen::Vector3d u = d / len;
      // Closing faster than the gap left allows: the excess goes, shared by the free masses.
      const double excess = (s.v[j] - s.v[i]).dot(u) + std::max(0.0, len - tolerance_m) / in.dt;
      if (excess >= 0) continue;
      s.v[i] += wi / (wi + wj) * excess * u;
      s.v[j] -= wj / (wi + wj) * excess * u;
    }
  }
  for (size_t i = 0; i < s.v.size(); ++i)
    if (!s.is_root(i)) s.v[i] -= g_dt;
}

}  // namespace hairlod
