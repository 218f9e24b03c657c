#pragma once
// Hair contact and length solved together, after a step (Gauss-Seidel
// rounds of two projections). The pairs of masses on different strands
// within kPairReach x the tolerance are found at the step's end (a pair a
// little apart can be pushed together by a neighbour's correction, so it is
// watched too); then up to `passes` rounds of
//   1. every watched pair closer than the tolerance pushed apart to
//      (1 + kPairMargin) x the tolerance, across the two strands
//      (push_apart, hair_contact.h: half each, a root does not move; the
//      pair's offset along the strands is kept, so a push does not slide a
//      strand's tail along its neighbour), then
//   2. each strand a push moved restored from its first moved mass outwards:
//      each mass back at rest length from its parent, towards where it is,
//      kept outside the scalp at that length (keep_outside_at_length, the
//      head at its end pose).
// When no watched pair is under the tolerance the pairs are found again (the
// rounds bring new ones together), at most kLooksAgain times, and the rounds
// stop when none is. The last word is the lengths' and the scalp's, so a
// strand ends at rest length and outside the surface (but where
// keep_outside_at_length gives up length); the margin keeps a pair the
// lengths move back a little above the tolerance. Positions only: velocities
// keep the step's. Strands in parallel for step 2; the answer does not depend
// on the thread count. Measured in results/accuracy/: dense hair needs many
// rounds (the demo's 300 strands 68 to 100 a step to converge, in a trial
// without a cap).
//
// With `sweep_first`, the watched pairs are first met in one sweep of
// follow-the-leader from the roots, mass index by mass index over all
// strands: each mass back at rest length from its parent if the parent
// moved, then parted from every watched neighbour under the tolerance whose
// index is lower (placed already: the mass takes the whole push) or the same
// (half each, both read from before the index's pushes), and put back at
// rest length after each push, then kept outside the scalp. A neighbour
// further out is left to part from it when its own index comes. A push is
// never undone by a restoration from nearer the root, as a round's can be;
// then the pairs are found again and the rounds go on from there.
//
// The rounds move masses far: on the violent shake about half of them more
// than a millimetre, some 18 mm, so pairs that were farther than the reach
// apart when the list was found come under the tolerance unwatched (after 64
// rounds the list held about 180 pairs under the tolerance, a fresh search
// 17 500; on the demo's scene the pairs left are all unwatched ones). With
// `refind_every` N > 0, after every N-th round the pairs are found again when
// a pair off the list may be under the tolerance: one that was farther than
// the reach apart when the list was found has had its two masses move more
// than (kPairReach - 1) x the tolerance between them, so while the two
// largest moves since sum to no more, the list holds every pair under the
// tolerance (a Verlet list's skin).
#include "collision/hair_broad_phase.h"
#include "sim/physics/integrators.h"

namespace hairlod {

inline constexpr double kPairReach = 1.5;    // pairs watched: closer than this x the tolerance
inline constexpr double kPairMargin = 0.05;  // pushed to (1 + this) x the tolerance
inline constexpr int kLooksAgain = 4;        // times the pairs are found again in a step, at most

struct ContactRounds {
  int passes = 0;            // at most this many rounds; 0: none
  bool sweep_first = false;  // a sweep from the roots before them
  int refind_every = 0;      // after every this many rounds, the pairs found again if one off the list
                             // may be under the tolerance (above); 0: never
};

struct PassesStats {
  int pairs_found = 0;  // under the tolerance at the step's end, before the rounds
  int rounds = 0;       // rounds run
  int looks = 1;        // times the pairs were found (after the sweep and with refind_every too)
  int refinds = 0;      // of those, after a round by refind_every
};

PassesStats contact_and_length_passes(HairState& s, const StepInputs& in, BroadPhase method, double tolerance_m,
                                      const ContactRounds& rounds);

// Every strand from its root outwards: each mass at rest length from its
// parent and outside the scalp (the head at in.pose1).
void restore_lengths_outside(HairState& s, const StepInputs& in);

}  // namespace hairlod
