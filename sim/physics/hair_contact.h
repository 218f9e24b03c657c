#pragma once
// Hair-hair collision in the simulator: close mass pairs on different
// skeletons (collision/hair_broad_phase.h), then the step's response
// (StepInputs::response):
//   paper       the same response as the scalp's (section 2.2: "the
//               specified response forces of Figure 6 are applied to the
//               collided mass"): velocity copied and zeroed, the force
//               paper_response_coefficient * v_before applied for one step
//   projection  the two masses pushed apart along their join to the
//               tolerance distance (half each; a root does not move), pair
//               after pair, their relative velocity along the join removed
//               if closing; then every moved mass whose whole move went
//               through the scalp (head at pose0) is pushed back out
#include "collision/hair_broad_phase.h"
#include "sim/physics/integrators.h"

namespace hairlod {

// Finds the pairs of the current positions by `method` and responds.
// Returns the number of pairs (and the pairs, when `found` is given).
int resolve_hair_contacts(HairState& s, const StepInputs& in, BroadPhase method, double tolerance_m,
                          std::vector<ClosePair>* found = nullptr);

// The pairs of different strands closer than tolerance_m (the positions are
// lent to the broad phase and given back).
std::vector<ClosePair> find_close_pairs(HairState& s, BroadPhase method, double tolerance_m, int threads);

// The projection response to `pairs`, one after another: a pair still
// closer than the tolerance is pushed apart to it along its join (half
// each; a root does not move), and with `velocities` loses its closing
// speed; a pair already apart is left alone (contacts push, never pull).
// Then every moved mass whose move went through the scalp (head at
// in.pose0) is pushed back out, or where its move out still meets the
// scalp, put back where it was. `moved` (when given) gets the masses moved;
// push_to_m > tolerance_m pushes a pair under the tolerance further, to
// push_to_m (0: to the tolerance). PushAlong::across_strands parts a pair
// across its two strands instead: the join's part along their tangents is
// kept and the rest lengthened until the join is at the distance, so
// side-by-side strands part sideways and neither slides along the other
// (along the join when its part across them is under a thousandth of it).
enum class PushAlong { join, across_strands };
void push_apart(HairState& s, const std::vector<ClosePair>& pairs, double tolerance_m, const StepInputs& in,
                bool velocities, std::vector<int>* moved = nullptr, double push_to_m = 0,
                PushAlong along = PushAlong::join);

// How a pair parts to the distance `target` (> len, its join d's length):
// along u by `by` in all, shared by the two masses (push_apart's rule;
// ti, tj the two strands' unit tangents, read only across strands).
struct PairParting {
  Eigen::Vector3d u;
  double by;
};
PairParting pair_parting(const Eigen::Vector3d& d, double len, double target, PushAlong along,
                         const Eigen::Vector3d& ti, const Eigen::Vector3d& tj);

}  // namespace hairlod
