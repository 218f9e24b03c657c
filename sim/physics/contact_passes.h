#pragma once
// Contact and length solved together, after a step: `passes` rounds of
//   1. the hair pairs found before the step (a few mm apart they stay
//      neighbours over a step) pushed apart to the tolerance where they are
//      closer (push_apart, hair_contact.h, positions only, the head at its
//      end pose), then
//   2. every strand's segment lengths restored from its root outwards, each
//      mass put back at rest length from its parent towards where it is and
//      kept outside the scalp at that length (keep_outside_at_length).
// The last word is the lengths' and the scalp's, so a strand ends at rest
// length and outside the surface (but where keep_outside_at_length gives up
// length). Positions only: velocities keep the step's (the hair response has
// already removed the pairs' closing speed). Strands in parallel for step 2;
// the answer does not depend on the thread count. Measured
// (results/accuracy/): the rounds take the scan under a violent shake to no
// mass inside the head and no stretch, but do not separate hair lying in
// layers (the run's accuracy report counts the pairs left).
#include "collision/hair_broad_phase.h"
#include "sim/physics/integrators.h"

namespace hairlod {

void contact_and_length_passes(HairState& s, const StepInputs& in, const std::vector<ClosePair>& pairs,
                                    double tolerance_m, int passes);

}  // namespace hairlod
