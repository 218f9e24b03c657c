#include "sim/scene/lift_roots.h"

namespace hairlod {

RootLift lift_roots_onto(const ScalpContact& surface, HairState& s) {
  RootLift out;
  const ScalpContact::StepPoses still(Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  const size_t n = size_t(s.masses_per_strand);
  for (size_t k = 0; k < size_t(s.strands()); ++k) {
    const Eigen::Vector3d root = s.root_head[k], normal = s.normal_head[k];
    Eigen::Vector3d point, face_normal;
    // From outside towards the root: the first surface met is the one over it.
    if (!surface.reached(still, root + kRootLiftReach_m * normal, root, point, face_normal)) continue;
    const double depth = (point - root).dot(normal);
    if (depth < kSkin_m || face_normal.dot(normal) <= 0) continue;
    const Eigen::Vector3d move = depth * normal;
    s.root_head[k] += move;
    for (size_t i = k * n; i < (k + 1) * n; ++i) s.x[i] += move;
    ++out.lifted, out.max_m = std::max(out.max_m, depth);
  }
  return out;
}

}  // namespace hairlod
