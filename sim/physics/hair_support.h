#pragma once
// Hair resting on hair, before a step: the speed each mass would move by in
// the step, v + dt g, loses its closing part along every close pair's join,
// but for the gap the pair has left to the tolerance (Gauss-Seidel sweeps
// over the pairs), and a mass the last step found on the scalp loses its
// speed into the scalp (its contact normal then, not the head's pose now);
// neither it nor a root gives to a pair. Enough sweeps carry the head's
// support up through the layers of hair lying on it, so the step does not
// press them into each other by its gravity (g dt^2: 2.7 mm at 1/60 s,
// beyond the 2 mm tolerance). v is left so that the step, which adds dt g
// again, moves each mass by the supported speed.
#include <vector>

#include "collision/hair_broad_phase.h"
#include "sim/physics/integrators.h"

namespace hairlod {

// pairs: close pairs of the current positions (within a reach beyond the
// tolerance, so pairs about to touch are held too). last_step: the scalp
// contacts of the step before (StepScratch::contact_normal), or null.
void support_hair(HairState& s, const StepInputs& in, const std::vector<ClosePair>& pairs, double tolerance_m,
                  int sweeps, const StepScratch* last_step);

}  // namespace hairlod
