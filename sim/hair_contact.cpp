#include "sim/hair_contact.h"

namespace hairlod {
namespace {

void paper_response(HairState& s, const HairPhysics& p, const std::vector<ClosePair>& pairs, double dt) {
  const double c = paper_response_coefficient(p);
  for (const ClosePair& pr : pairs)
    for (int i : {pr.i, pr.j})
      if (!s.is_root(size_t(i))) s.v[size_t(i)] *= c * dt / s.mass_kg;  // zeroed, then the force for one step
}

void push_apart(HairState& s, const std::vector<ClosePair>& pairs, double tolerance_m, const StepInputs& in) {
  const ScalpContact::StepPoses poses(in.pose0, in.pose0);
  for (const ClosePair& pr : pairs) {
    const size_t i = size_t(pr.i), j = size_t(pr.j);
    const Eigen::Vector3d d = s.x[j] - s.x[i];
    const double len = d.norm();
    const double wi = s.is_root(i) ? 0 : 1, wj = s.is_root(j) ? 0 : 1;
    if (len == 0 || wi + wj == 0) continue;
    const Eigen::Vector3d u = d / len;
    const double push = (tolerance_m - len) / (wi + wj);
    const Eigen::Vector3d xi = s.x[i], xj = s.x[j];
    s.x[i] -= wi * push * u;
    s.x[j] += wj * push * u;
    if (in.scalp) {
      push_out_of_scalp(*in.scalp, poses, *in.physics, xi, s.x[i], nullptr);
      push_out_of_scalp(*in.scalp, poses, *in.physics, xj, s.x[j], nullptr);
    }
    const double closing = (s.v[j] - s.v[i]).dot(u);
    if (closing < 0) {
      s.v[i] += wi / (wi + wj) * closing * u;
      s.v[j] -= wj / (wi + wj) * closing * u;
    }
  }
}

}  // namespace

int resolve_hair_contacts(HairState& s, const StepInputs& in, BroadPhase method, double tolerance_m) {
  thread_local StrandSet set;  // the broad phase's own struct; reused, so no allocation once sized
  set.masses_per_strand = s.masses_per_strand;
  set.positions = s.x;
  const std::vector<ClosePair> pairs = close_pairs(set, tolerance_m, method);
  if (in.response == ContactResponse::paper) paper_response(s, *in.physics, pairs, in.dt);
  else push_apart(s, pairs, tolerance_m, in);
  return int(pairs.size());
}

}  // namespace hairlod
