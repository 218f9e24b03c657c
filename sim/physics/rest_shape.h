#pragma once
// The rest shape of a styled or groomed hair: what the shape force
// (forces.h: f_i += k_s (x_{i-1} + R o_i - x_i)) pulls each mass back to.
//   geometric  o_i = R^T (x_i - x_{i-1}): the style itself. At rest under
//              gravity it sags until the shape force carries each mass's
//              weight, |x - style| ~ m g / k_s per segment, added up along
//              the strand.
//   sag_free   o_i = R^T (x_i - x_{i-1} - f_i / k_s), f_i every other force
//              on mass i at the style with v = 0 (gravity, bending springs):
//              the shape force then balances them exactly, so the style is
//              a static equilibrium of the simulator at frame 0. The idea of
//              Hsu et al. 2023 ("Sag-Free Initialization for Strand-Based
//              Hybrid Hair Simulation": rest parameters solved so that the
//              internal forces cancel gravity at the groomed shape), for this
//              model; contacts carry no weight here, so the style is first
//              put outside the collider (contact_passes.h) and then touches
//              nothing at rest.
// Both leave positions and velocities alone and hold for the head at
// world_from_head (gravity is read in the head frame there).
#include "sim/physics/hair_state.h"

namespace hairlod {

enum class RestShape { geometric, sag_free };

// Sets s.shape_head from s.x. Throws Error for sag_free with a shape
// stiffness of 0 (nothing could hold the style).
void set_rest_shape(HairState& s, const HairPhysics& p, const Eigen::Isometry3d& world_from_head, RestShape how);

}  // namespace hairlod
