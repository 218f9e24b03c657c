#include "sim/physics/contact_passes.h"

#include <algorithm>
#include <cstdint>

#include "core/parallel_for.h"
#include "sim/physics/hair_contact.h"

namespace hairlod {
namespace {

// Mass i's place at rest length from its parent, towards x.
Eigen::Vector3d at_rest_length(const HairState& s, size_t i, const Eigen::Vector3d& x) {
  const Eigen::Vector3d d = x - s.x[i - 1];
  const double len = d.norm();
  return s.x[i - 1] + s.rest(i) * (len > 0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d(0, -1, 0));
}

Eigen::Vector3d unit(const Eigen::Vector3d& v) {
  const double len = v.norm();
  return len > 0 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::Zero();
}

// Strand k from mass `from` (a global index; its root is never moved)
// outwards: each mass at rest length from its parent, outside the scalp.
void restore_lengths(HairState& s, const ScalpContact* scalp, const ScalpContact::StepPoses& end_poses, size_t k,
                     size_t from) {
  const size_t n = size_t(s.masses_per_strand), base = k * n;
  for (size_t i = std::max(from, base + 1); i < base + n; ++i) {
    s.x[i] = at_rest_length(s, i, s.x[i]);
    if (scalp) keep_mass_outside(*scalp, end_poses, s, i);
  }
}

// The watched pairs (within kPairReach x the tolerance) and how many are under the tolerance; the
// positions they were found at into found_at when given (refind_every only).
int watch(HairState& s, BroadPhase method, double tolerance_m, int threads, std::vector<ClosePair>& pairs,
          std::vector<Eigen::Vector3d>* found_at) {
  pairs = find_close_pairs(s, method, kPairReach * tolerance_m, threads);
  if (found_at) *found_at = s.x;
  int under = 0;
  for (const ClosePair& p : pairs) under += (s.x[size_t(p.j)] - s.x[size_t(p.i)]).norm() <= tolerance_m;
  return under;
}

// Whether a pair off the watched list (found at found_at) may be under the tolerance: such a pair was
// farther than kPairReach x the tolerance apart then, so its masses have moved more than
// (kPairReach - 1) x the tolerance between them; no two have while the two largest moves sum to no
// more (contact_passes.h, refind_every).
bool may_have_missed(const HairState& s, const std::vector<Eigen::Vector3d>& found_at, double tolerance_m) {
  double largest = 0, next = 0;
  for (size_t i = 0; i < s.x.size(); ++i) {
    const double d = (s.x[i] - found_at[i]).norm();
    if (d > largest) next = largest, largest = d;
    else if (d > next) next = d;
  }
  return largest + next >= (kPairReach - 1) * tolerance_m;
}

// The sweep of contact_and_length_passes' sweep_first (contact_passes.h).
// Within one mass index the strands run in parallel: each writes only its own
// mass of that index and reads lower indices, which no one writes any more,
// or `placed`, the index's masses before its pushes.
void sweep_from_roots(HairState& s, const StepInputs& in, const std::vector<ClosePair>& pairs, double tolerance_m) {
  const size_t n = size_t(s.masses_per_strand), total = s.x.size();
  const int strands = s.strands();
  // Each mass's watched neighbours (compressed rows, in the pairs' order).
  std::vector<int> first(total + 1, 0), near(2 * pairs.size());
  for (const ClosePair& p : pairs) ++first[size_t(p.i) + 1], ++first[size_t(p.j) + 1];
  for (size_t i = 0; i < total; ++i) first[i + 1] += first[i];
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (const ClosePair& p : pairs) near[size_t(fill[size_t(p.i)]++)] = p.j, near[size_t(fill[size_t(p.j)]++)] = p.i;

  const ScalpContact::StepPoses end_poses(in.pose1, in.pose1);
  const double target = (1 + kPairMargin) * tolerance_m;
  std::vector<char> moved(static_cast<size_t>(strands), 0);  // a mass of the strand has moved
  std::vector<Eigen::Vector3d> placed(static_cast<size_t>(strands));
  for (size_t m = 1; m < n; ++m) {
    parallel_ranges(in.threads, strands, 64, [&](int a, int b) {
      for (size_t k = size_t(a); k < size_t(b); ++k) {
        const size_t i = k * n + m;
        if (moved[k]) s.x[i] = at_rest_length(s, i, s.x[i]);
        placed[k] = s.x[i];
      }
    });
    parallel_ranges(in.threads, strands, 64, [&](int a, int b) {
      for (size_t k = size_t(a); k < size_t(b); ++k) {
        const size_t i = k * n + m;
        // Where a mass of this index or lower is: placed, or before its pushes.
        const auto where = [&](size_t q) -> const Eigen::Vector3d& { return q % n == m ? placed[q / n] : s.x[q]; };
        // Its tangent from its parent (a root's: to its first mass).
        const auto tangent = [&](size_t q) {
          return q % n == 0 ? unit(where(q + 1) - s.x[q]) : unit(where(q) - s.x[q - 1]);
        };
        Eigen::Vector3d x = placed[k];
        bool pushed = false;
        for (int r = first[i]; r < first[i + 1]; ++r) {
          const size_t q = size_t(near[size_t(r)]);
          if (q % n > m) continue;  // further out: it parts from this mass when its index comes
          const Eigen::Vector3d d = x - where(q);
          const double len = d.norm();
          if (len >= tolerance_m) continue;
          const PairParting part =
              pair_parting(d, len, target, PushAlong::across_strands, unit(x - s.x[i - 1]), tangent(q));
          x = at_rest_length(s, i, x + (q % n == m ? 0.5 : 1.0) * part.by * part.u);
          pushed = true;
        }
        if (!pushed && !moved[k]) continue;
        s.x[i] = x;
        moved[k] = 1;
        if (in.scalp) keep_mass_outside(*in.scalp, end_poses, s, i);
      }
    });
  }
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
                                      const ContactRounds& rounds) {
  PassesStats st;
  std::vector<ClosePair> pairs;
  std::vector<Eigen::Vector3d> found_at;  // refind_every only: every position, copied at each search
  std::vector<Eigen::Vector3d>* const keep = rounds.refind_every > 0 ? &found_at : nullptr;
  st.pairs_found = watch(s, method, tolerance_m, in.threads, pairs, keep);
  if (st.pairs_found == 0) return st;
  if (rounds.sweep_first) {
    sweep_from_roots(s, in, pairs, tolerance_m);
    ++st.looks;
    if (watch(s, method, tolerance_m, in.threads, pairs, keep) == 0) return st;
  }
  int looks_again = 0;
  const ScalpContact::StepPoses end_poses(in.pose1, in.pose1);
  const StepInputs no_scalp;  // the pushes skip the scalp: the lengths after them keep it
  const size_t n = size_t(s.masses_per_strand);
  std::vector<int> moved, touched;
  std::vector<size_t> first(size_t(s.strands()), SIZE_MAX);  // per strand: the first mass a round's pushes moved
  while (st.rounds < rounds.passes) {
    push_apart(s, pairs, tolerance_m, no_scalp, false, &moved, (1 + kPairMargin) * tolerance_m,
               PushAlong::across_strands);
    if (moved.empty()) {
      // The watched pairs are apart: look again, for pairs the rounds brought together.
      if (looks_again == kLooksAgain || watch(s, method, tolerance_m, in.threads, pairs, keep) == 0) break;
      ++looks_again, ++st.looks;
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
    if (rounds.refind_every > 0 && st.rounds % rounds.refind_every == 0 && st.rounds < rounds.passes &&
        may_have_missed(s, found_at, tolerance_m)) {
      watch(s, method, tolerance_m, in.threads, pairs, keep);
      ++st.looks, ++st.refinds;
    }
  }
  return st;
}

}  // namespace hairlod
