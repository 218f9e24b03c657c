#include "sim/hair_contact.h"

namespace hairlod {

std::vector<ClosePair> hair_pairs(const HairState& s, double tolerance_m, BroadPhase method) {
  thread_local StrandSet set;  // positions copied: the broad phase takes its own struct
  set.masses_per_strand = s.masses_per_strand;
  set.positions = s.x;
  return close_pairs(set, tolerance_m, method);
}

HairContactStats paper_hair_response(HairState& s, const HairPhysics& p, const std::vector<ClosePair>& pairs, double dt) {
  const double c = p.scalp_friction_n_s_per_m + p.scalp_absorption_n_s_per_m - p.scalp_repulsion_n_s_per_m;
  for (const ClosePair& pr : pairs)
    for (int i : {pr.i, pr.j}) {
      if (s.is_root(size_t(i))) continue;
      s.v[size_t(i)] *= c * dt / s.mass_kg;  // zeroed, then the response force for one step
    }
  return {int(pairs.size())};
}

HairContactStats project_hair_pairs(HairState& s, const std::vector<ClosePair>& pairs, double tolerance_m,
                                    const ScalpContact* scalp, const HairPhysics* p, const Eigen::Isometry3d& pose) {
  const ScalpContact::StepPoses poses(pose, pose);
  for (const ClosePair& pr : pairs) {
    const size_t i = size_t(pr.i), j = size_t(pr.j);
    const Eigen::Vector3d d = s.x[j] - s.x[i];
    const double len = d.norm();
    if (len == 0) continue;
    const Eigen::Vector3d u = d / len;
    const double wi = s.is_root(i) ? 0 : 1, wj = s.is_root(j) ? 0 : 1;
    if (wi + wj == 0) continue;
    const double push = (tolerance_m - len) / (wi + wj);
    const Eigen::Vector3d xi = s.x[i], xj = s.x[j];
    s.x[i] -= wi * push * u;
    s.x[j] += wj * push * u;
    if (scalp) {
      push_out_of_scalp(*scalp, poses, *p, xi, s.x[i], nullptr);
      push_out_of_scalp(*scalp, poses, *p, xj, s.x[j], nullptr);
    }
    const double closing = (s.v[j] - s.v[i]).dot(u);
    if (closing < 0) {
      s.v[i] += wi / (wi + wj) * closing * u;
      s.v[j] -= wj / (wi + wj) * closing * u;
    }
  }
  return {int(pairs.size())};
}

}  // namespace hairlod
