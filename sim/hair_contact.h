#pragma once
// Hair-hair collision in the simulator: close mass pairs on different
// skeletons (collision/hair_broad_phase.h), then a response.
//   paper       the same response as the scalp's (section 2.2: "the
//               specified response forces of Figure 6 are applied to the
//               collided mass"): velocity copied and zeroed, the force
//               (friction + absorption - repulsion) * v_before applied for
//               one step of dt
//   projection  the two masses pushed apart along their join to the
//               tolerance distance (half each; a root does not move) and
//               their relative velocity along the join removed if closing
#include <vector>

#include "collision/hair_broad_phase.h"
#include "sim/hair_state.h"
#include "sim/scalp_contact.h"

namespace hairlod {

struct HairContactStats {
  int pairs = 0;
};

// Pairs of the current positions; the same on every call for the same state.
std::vector<ClosePair> hair_pairs(const HairState& s, double tolerance_m, BroadPhase method);

HairContactStats paper_hair_response(HairState& s, const HairPhysics& p, const std::vector<ClosePair>& pairs, double dt);
// With a scalp, a mass pushed through the surface goes back out
// (push_out_of_scalp, head at `pose`).
HairContactStats project_hair_pairs(HairState& s, const std::vector<ClosePair>& pairs, double tolerance_m,
                                    const ScalpContact* scalp = nullptr, const HairPhysics* p = nullptr,
                                    const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

}  // namespace hairlod
