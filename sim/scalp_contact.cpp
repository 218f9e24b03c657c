#include "sim/scalp_contact.h"

#include <variant>

#include "collision/sdf_grid.h"
#include "collision/swept_point_scalp.h"

namespace hairlod {

struct ScalpContact::Impl {
  ScalpMethod method = ScalpMethod::none;
  std::unique_ptr<PointScalpCollider> point;
  std::unique_ptr<SdfGridCollider> sdf;
  std::unique_ptr<SweptPointScalpCollider> swept;

  PointHit at(const Eigen::Vector3d& p) const {
    if (point) return point->query(p);
    if (sdf) return sdf->query(p);
    if (swept) {
      const SweptHit h = swept->query(p, p);
      return {h.hit, h.face, h.point, h.normal, 0};
    }
    return {};
  }
};

ScalpContact::ScalpContact(const TriMesh& scalp, ScalpMethod method, const ShellParams& shell)
    : impl_(std::make_unique<Impl>()) {
  impl_->method = method;
  switch (method) {
    case ScalpMethod::none: break;
    case ScalpMethod::paper_exhaustive:
      impl_->point = std::make_unique<PointScalpCollider>(scalp, shell, PointScalpMethod::exhaustive);
      break;
    case ScalpMethod::paper_binary_search:
      impl_->point = std::make_unique<PointScalpCollider>(scalp, shell, PointScalpMethod::binary_search);
      break;
    case ScalpMethod::bvh:
      impl_->point = std::make_unique<PointScalpCollider>(scalp, shell, PointScalpMethod::bvh);
      break;
    case ScalpMethod::sdf_grid: impl_->sdf = std::make_unique<SdfGridCollider>(scalp, shell); break;
    case ScalpMethod::swept: impl_->swept = std::make_unique<SweptPointScalpCollider>(scalp, shell); break;
  }
}

ScalpContact::~ScalpContact() = default;
ScalpContact::ScalpContact(ScalpContact&&) noexcept = default;
ScalpMethod ScalpContact::method() const { return impl_->method; }

bool ScalpContact::touching(const Eigen::Isometry3d& pose, const Eigen::Vector3d& x) const {
  return impl_->method != ScalpMethod::none && impl_->at(pose.inverse() * x).hit;
}

bool ScalpContact::reached(const Eigen::Isometry3d& pose0, const Eigen::Vector3d& x0, const Eigen::Isometry3d& pose1,
                           const Eigen::Vector3d& x1, Eigen::Vector3d& surface, Eigen::Vector3d& normal) const {
  const Impl& im = *impl_;
  if (im.method == ScalpMethod::none) return false;
  const Eigen::Vector3d h1 = pose1.inverse() * x1;
  if (im.swept) {
    const SweptHit h = im.swept->query(pose0.inverse() * x0, h1);
    if (!h.hit) return false;
    // The contact point on the triangle's plane nearest to where the mass ended.
    const Eigen::Vector3d on_plane = h1 - (h1 - h.point).dot(h.normal) * h.normal;
    surface = pose1 * on_plane, normal = pose1.linear() * h.normal;
    return true;
  }
  const PointHit h = im.at(h1);
  if (!h.hit) return false;
  surface = pose1 * h.closest, normal = pose1.linear() * h.normal;
  return true;
}

int paper_scalp_response(HairState& s, const HairPhysics& p, const ScalpContact& scalp,
                         const Eigen::Isometry3d& pose, std::vector<Eigen::Vector3d>& f) {
  if (scalp.method() == ScalpMethod::none) return 0;
  const double c = p.scalp_friction_n_s_per_m + p.scalp_absorption_n_s_per_m - p.scalp_repulsion_n_s_per_m;
  int contacts = 0;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (s.is_root(i) || !scalp.touching(pose, s.x[i])) continue;
    const Eigen::Vector3d before = s.v[i];
    s.v[i].setZero();
    f[i] += c * before;
    ++contacts;
  }
  return contacts;
}

int project_out_of_scalp(HairState& s, const std::vector<Eigen::Vector3d>& x_prev, const HairPhysics& p,
                         const ScalpContact& scalp, const Eigen::Isometry3d& pose0, const Eigen::Isometry3d& pose1) {
  if (scalp.method() == ScalpMethod::none) return 0;
  int moved = 0;
  Eigen::Vector3d surface, n;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (s.is_root(i) || !scalp.reached(pose0, x_prev[i], pose1, s.x[i], surface, n)) continue;
    // Back onto the surface (only if the mass is behind it), then the velocity.
    if ((s.x[i] - surface).dot(n) < 0) s.x[i] = surface;
    const double vn = s.v[i].dot(n);
    if (vn < 0) {
      s.v[i] -= vn * n;
      Eigen::Vector3d vt = s.v[i] - s.v[i].dot(n) * n;
      const double t = vt.norm(), cut = p.coulomb_mu * -vn;
      s.v[i] -= t > cut ? (cut / t) * vt : vt;
    }
    ++moved;
  }
  return moved;
}

}  // namespace hairlod
