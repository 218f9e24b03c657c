#include "sim/physics/contact_passes.h"

#include "sim/physics/hair_contact.h"

namespace hairlod {
namespace {

// Strand k from its root outwards: each mass at rest length from its parent, outside the scalp.
void restore_lengths(HairState& s, const StepInputs& in, const ScalpContact::StepPoses& end_poses, size_t k) {
  const size_t n = size_t(s.masses_per_strand), base = k * n;
  for (size_t i = base + 1; i < base + n; ++i) {
    const Eigen::Vector3d d = s.x[i] - s.x[i - 1];
    const double len = d.norm();
    s.x[i] = s.x[i - 1] + s.rest_length_m * (len > 0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d(0, -1, 0));
    if (in.scalp) keep_outside_at_length(*in.scalp, end_poses, s.x[i - 1], s.rest_length_m, s.x[i]);
  }
}

}  // namespace

void contact_and_length_passes(HairState& s, const StepInputs& in, const std::vector<ClosePair>& pairs,
                               double tolerance_m, int passes) {
  StepInputs at_end = in;
  at_end.pose0 = in.pose1;
  const ScalpContact::StepPoses end_poses(in.pose1, in.pose1);
  const int strands = s.strands();
  for (int pass = 0; pass < passes; ++pass) {
    if (!pairs.empty()) push_apart(s, pairs, tolerance_m, at_end, false);
#pragma omp parallel for schedule(static) num_threads(in.threads) if (in.threads > 1)
    for (int k = 0; k < strands; ++k) restore_lengths(s, in, end_poses, size_t(k));
  }
}

}  // namespace hairlod
