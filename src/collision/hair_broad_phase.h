#pragma once
// Hair-hair collision candidates: every pair of masses on different strands
// closer than a tolerance (the paper: "comparing the nearness of the two mass
// coordinates ... by tolerating some amount of error"). Three ways, one
// answer (the same sorted pair list):
//   exhaustive    every mass against every mass of every other strand, the
//                 paper's O(N^3) per frame for N strands of N masses
//   strand_boxes  the paper's per-strand bounding boxes (min/max of the
//                 masses, grown by the tolerance): a mass is tested against a
//                 strand's masses only when it is inside that strand's box
//   uniform_grid  cells of size = tolerance (from the set's min corner, so
//                 10 km from the origin costs no precision), masses sorted
//                 by cell key; each cell meets its 26 neighbours once
//                 (a half stencil swept with cursors, no hash lookups)
// All three evaluate the same predicate on the input coordinates; the
// pruning of the last two is conservative by a few ulps, so the lists are
// identical, not merely close. Invalid input (tolerance <= 0 or not finite,
// masses_per_strand <= 0 or not dividing the position count, a non-finite
// position) throws hairlod::Error.
#include <vector>

#include <Eigen/Core>

namespace hairlod {

// Strands of equal mass count, struct-of-arrays: mass m of strand s is
// positions[s * masses_per_strand + m].
struct StrandSet {
  std::vector<Eigen::Vector3d> positions;
  int masses_per_strand = 0;
  int strands() const { return masses_per_strand ? int(positions.size()) / masses_per_strand : 0; }
};

// Masses i < j (global indices into StrandSet::positions) on different
// strands with |p_i - p_j| <= tolerance.
struct ClosePair {
  int i = 0, j = 0;
  bool operator==(const ClosePair&) const = default;
  auto operator<=>(const ClosePair&) const = default;
};

enum class BroadPhase { exhaustive, strand_boxes, uniform_grid };
const char* broad_phase_name(BroadPhase b);  // "paper_exhaustive", "paper_strand_boxes", "uniform_grid"

struct BroadPhaseStats {
  long long distance_tests = 0;  // mass-mass distance evaluations
  long long box_tests = 0;       // mass-box tests (strand_boxes)
};

// Sorted by (i, j). threads > 1: uniform_grid sweeps runs of cells in
// parallel (the same list).
std::vector<ClosePair> close_pairs(const StrandSet& strands, double tolerance_m, BroadPhase method,
                                   BroadPhaseStats* stats = nullptr, int threads = 1);

}  // namespace hairlod
