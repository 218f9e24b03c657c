#include "sim/physics/rest_shape.h"

#include "core/error.h"
#include "sim/physics/forces.h"

namespace hairlod {

void set_rest_shape(HairState& s, const HairPhysics& p, const Eigen::Isometry3d& world_from_head, RestShape how) {
  if (how == RestShape::sag_free && p.shape_stiffness_n_per_m <= 0)
    throw Error("a sag-free start needs a shape stiffness above 0 (hair.shape_stiffness_n_per_m)");
  Forces f(s.x.size(), Eigen::Vector3d::Zero());
  if (how == RestShape::sag_free) {
    add_gravity(s, p, f);
    add_bending(s, p, f);  // at rest: no air friction, and the segments are at rest length
  }
  const Eigen::Matrix3d head_from_world = world_from_head.linear().transpose();
  s.shape_head.assign(s.x.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (s.is_root(i)) continue;
    Eigen::Vector3d offset = s.x[i] - s.x[i - 1];
    if (how == RestShape::sag_free) offset -= f[i] / p.shape_stiffness_n_per_m;
    s.shape_head[i] = head_from_world * offset;
  }
}

}  // namespace hairlod
