#include "sim/physics/contact_passes.h"

#include <algorithm>
#include <cstdint>

#include "core/parallel_for.h"
#include "sim/physics/hair_contact.h"

namespace hairlod {
namespace {

// Strand k from mass `from` (a global index; its root is never moved)
// outwards: each mass at rest length from its parent, outside the scalp.
void restore_lengths(HairState& s, const ScalpContact* scalp, const ScalpContact::StepPoses& end_poses, size_t k,
                     size_t from) {
  const size_t n = size_t(s.masses_per_strand), base = k * n;
  for (size_t i = std::max(from, base + 1); i < base + n; ++i) {
    const Eigen::Vector3d d = s.x[i] - s.x[i - 1];
    const double len = d.norm();
    s.x[i] = s.x[i - 1] + s.rest(i) * (len > 0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d(0, -1, 0));
    if (scalp) keep_mass_outside(*scalp, end_poses, s, i);
  }
}

// The watched pairs (within kPairReach x the tolerance) and how many are under the tolerance.
int watch(HairState& s, BroadPhase method, double tolerance_m, int threads, std::vector<ClosePair>& pairs) {
  pairs = find_close_pairs(s, method, kPairReach * tolerance_m, threads);
  int under = 0;
  for (const ClosePair& p : pairs) under += (s.x[size_t(p.j)] - s.x[size_t(p.i)]).norm() <= tolerance_m;
  return under;
}

}  // namespace

void restore_lengths_outside(HairState& s, const StepInputs& in) {
  const ScalpContact::StepPoses end_poses(in.pose1, in.pose1);
  const int strands = s.strands();
  parallel_ranges(in.threads, strands, 4, [&](int first, int last) {
    for (int k = first; k < last; ++k) restore_lengths(s, in.scalp, end_poses, size_t(k), 0);
  });
}

PassesStats contact_and_length_passes(HairState& s, const StepInputs& in, BroadPhase method, double tolerance_m,
                                      int passes) {
  PassesStats st;
  std::vector<ClosePair> pairs;
  st.pairs_found = watch(s, method, tolerance_m, in.threads, pairs);
  if (st.pairs_found == 0) return st;
  const ScalpContact::StepPoses end_poses(in.pose1, in.pose1);
  const StepInputs no_scalp;  // the pushes skip the scalp: the lengths after them keep it
  const size_t n = size_t(s.masses_per_strand);
  std::vector<int> moved, touched;
  std::vector<size_t> first(size_t(s.strands()), SIZE_MAX);  // per strand: the first mass a round's pushes moved
  while (st.rounds < passes) {
    push_apart(s, pairs, tolerance_m, no_scalp, false, &moved, (1 + kPairMargin) * tolerance_m,
               PushAlong::across_strands);
    if (moved.empty()) {
      // The watched pairs are apart: look again, for pairs the rounds brought together.
      if (st.looks == 1 + kLooksAgain || watch(s, method, tolerance_m, in.threads, pairs) == 0) break;
      ++st.looks;
      continue;
    }
    ++st.rounds;
    touched.clear();
    for (const int i : moved) {
      const size_t k = size_t(i) / n;
      if (first[k] == SIZE_MAX) touched.push_back(int(k));
      first[k] = std::min(first[k], size_t(i));
    }
    const int count = int(touched.size());
    parallel_ranges(in.threads, count, 4, [&](int from, int to) {
      for (int t = from; t < to; ++t) {
        const size_t k = size_t(touched[size_t(t)]);
        restore_lengths(s, in.scalp, end_poses, k, first[k]);
        first[k] = SIZE_MAX;
      }
    });
  }
  return st;
}

}  // namespace hairlod
