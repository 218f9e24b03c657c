#include "sim/scene/comb_field.h"

#include <cmath>

namespace hairlod {

Eigen::Vector3d comb_direction(const CombField& f, const Eigen::Vector3d& p) {
  const Eigen::Vector3d out = (p - f.centre).normalized();
  const double dx = p.x() - f.parting_x_m;
  const double on_top = std::max(0.0, out.y());  // the parting is on top of the head
  const Eigen::Vector3d back(0, -0.3, -1);
  const Eigen::Vector3d side = (dx >= 0 ? 1.5 : -1.5) * on_top * std::exp(-std::abs(dx) / 0.03) * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d to_whorl = p - f.whorl;
  const double w = std::exp(-to_whorl.squaredNorm() / (f.whorl_radius_m * f.whorl_radius_m));
  const Eigen::Vector3d swirl = out.cross(to_whorl).normalized();
  Eigen::Vector3d d = (1 - w) * (back + side).normalized();
  if (to_whorl.norm() > 1e-9) d += w * swirl;
  d -= d.dot(out) * out;
  if (d.norm() < 1e-9) d = out.unitOrthogonal();
  return d.normalized();
}

}  // namespace hairlod
