#pragma once
// Contact and length solved together, after a step: `passes` rounds of
//   1. the hair pairs found before the step (a few mm apart they stay
//      neighbours over a step) pushed apart to the tolerance where they are
//      closer (push_apart, hair_contact.h, positions only, the head at its
//      end pose), then
//   2. every strand's segment lengths restored from its root outwards, each
//      mass put back at rest length from its parent towards where it is and
//      kept outside the scalp at that length (keep_outside_at_length).
// Round after round the pushes and the lengths agree more; the last word is
// the lengths' and the scalp's, so a strand ends at rest length and outside
// the surface, and the pairs still under the tolerance are what the rounds
// could not separate (counted by the run's accuracy report). Positions
// only: velocities keep the step's (the hair response has already removed
// the pairs' closing speed). Strands in parallel for step 2; the answer
// does not depend on the thread count.
#include "collision/hair_broad_phase.h"
#include "sim/physics/integrators.h"

namespace hairlod {

struct PassStats {
  int scalp_contacts = 0;  // masses kept outside over the rounds
};

PassStats contact_and_length_passes(HairState& s, const StepInputs& in, const std::vector<ClosePair>& pairs,
                                    double tolerance_m, int passes);

}  // namespace hairlod
