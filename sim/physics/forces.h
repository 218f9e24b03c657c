#pragma once
// The forces on the masses, each a stateless kernel that adds to f (one
// entry per mass; roots get forces too, the integrators ignore them).
//   gravity       f_i += m g (0, -1, 0)
//   springs       for each segment (i, j = i + 1), d = x_j - x_i, u = d / |d|:
//                 f_i += [k (|d| - L) + c ((v_j - v_i) . u)] u,  f_j -= the same
//                 (L the segment's rest length, HairState::rest)
//   bending       the same spring law between i and i + 2 with its rest
//                 length L_{i+1} + L_{i+2} and stiffness k_b (a linear stand-in for
//                 bending stiffness; 0 in the paper's model)
//   air friction  f_i += -c_air (v_i - wind)        (the paper's, plus wind)
// (The shape force that holds a style is follow-the-leader's: integrators.h.)
#include <utility>
#include <vector>

#include "sim/physics/hair_state.h"

namespace hairlod {

using Forces = std::vector<Eigen::Vector3d>;

// Strands [first, first + count); the default is every strand.
struct StrandRange {
  int first = 0, count = -1;  // -1: to the last strand
};
// The masses [first, second) of the range.
std::pair<size_t, size_t> masses_of(const HairState& s, StrandRange r);

void add_gravity(const HairState& s, const HairPhysics& p, Forces& f, StrandRange r = {});
void add_springs(const HairState& s, const HairPhysics& p, Forces& f);
void add_bending(const HairState& s, const HairPhysics& p, Forces& f, StrandRange r = {});
void add_air_friction(const HairState& s, const HairPhysics& p, Forces& f, StrandRange r = {});

// All of the above: f is resized and overwritten.
void total_forces(const HairState& s, const HairPhysics& p, Forces& f);

// Kinetic + gravitational + spring (and bending) energy, J: what the
// stability tests watch (the roots' kinetic energy included).
double total_energy(const HairState& s, const HairPhysics& p);

// Largest |x_{i+1} - x_i| / L - 1 over all segments.
double max_stretch(const HairState& s);
// The q-th quantile (0..1) of the segments' |x_{i+1} - x_i| / L - 1.
double stretch_quantile(const HairState& s, double q);

}  // namespace hairlod
