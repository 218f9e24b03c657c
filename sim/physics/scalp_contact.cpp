#include "sim/physics/scalp_contact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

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

bool ScalpContact::touching(const Eigen::Isometry3d& head_from_world, const Eigen::Vector3d& x) const {
  return impl_->method != ScalpMethod::none && impl_->at(head_from_world * x).hit;
}

bool ScalpContact::reached(const StepPoses& poses, const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                           Eigen::Vector3d& surface, Eigen::Vector3d& normal) const {
  const Impl& im = *impl_;
  if (im.method == ScalpMethod::none) return false;
  const Eigen::Isometry3d& pose1 = poses.pose1;
  const Eigen::Vector3d h1 = poses.head_from_world1 * x1;
  if (im.swept) {
    const SweptHit h = im.swept->query(poses.head_from_world0 * x0, h1);
    if (!h.hit) return false;
    // Where the path met the scalp (the first contact): a mass is never put
    // anywhere its path did not go.
    surface = pose1 * h.point, normal = pose1.linear() * h.normal;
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
  const double c = paper_response_coefficient(p);
  int contacts = 0;
  const Eigen::Isometry3d head_from_world = pose.inverse();
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (s.is_root(i) || !scalp.touching(head_from_world, s.x[i])) continue;
    const Eigen::Vector3d before = s.v[i];
    s.v[i].setZero();
    f[i] += c * before;
    ++contacts;
  }
  return contacts;
}

void put_outside(const Eigen::Vector3d& surface, const Eigen::Vector3d& n, Eigen::Vector3d& x, bool along_normal) {
  const double height = (x - surface).dot(n);
  if (height < kSkin_m) x = along_normal ? Eigen::Vector3d(x + (kSkin_m - height) * n) : Eigen::Vector3d(surface + kSkin_m * n);
}

bool push_out_of_scalp(const ScalpContact& scalp, const ScalpContact::StepPoses& poses, const HairPhysics& p,
                       const Eigen::Vector3d& x0, Eigen::Vector3d& x, Eigen::Vector3d* v, bool along_normal) {
  Eigen::Vector3d surface, n;
  if (!scalp.reached(poses, x0, x, surface, n)) return false;
  put_outside(surface, n, x, along_normal);
  if (!v) return true;
  const double vn = v->dot(n);
  if (vn < 0) {
    *v -= vn * n;
    const Eigen::Vector3d vt = *v - v->dot(n) * n;
    const double t = vt.norm(), cut = p.coulomb_mu * -vn;
    *v -= t > cut ? Eigen::Vector3d((cut / t) * vt) : vt;
  }
  return true;
}

namespace {

// The point of the sphere |x - parent| = L nearest x with (x - surface) . n >= skin;
// false when x is already on that side (nothing to turn).
bool turn_onto_plane(const Eigen::Vector3d& parent, double length_m, const Eigen::Vector3d& surface,
                     const Eigen::Vector3d& n, Eigen::Vector3d& x) {
  Eigen::Vector3d d = x - parent;
  d = d.norm() > 0 ? Eigen::Vector3d(d.normalized()) : n;
  const double lowest = std::clamp(-((parent - surface).dot(n) - kSkin_m) / length_m, -1.0, 1.0);  // least d . n
  if (d.dot(n) >= lowest) return false;
  Eigen::Vector3d t = d - d.dot(n) * n;
  t = t.norm() > 1e-12 ? Eigen::Vector3d(t.normalized()) : n.unitOrthogonal();
  x = parent + length_m * (lowest * n + std::sqrt(1 - lowest * lowest) * t);
  return true;
}

// Where turns onto contact planes did not get the segment start -> x clear (its last contact: surface
// and n). Rest length kept if a clear direction is found: to the points below turned to rest length
// about the parent, then to 26 directions around it (the cube's faces, edges and corners), the nearest
// the segment's first; else length given up before the contact: out along the normal by its depth,
// back to where the segment met the surface (lifted by the skin), or along the segment to a skin
// short of that, whichever keeps the length best; else the segment's start. Each is taken only if the
// segment to it meets nothing (out of one face's plane can be into another part of the head: a
// crease, an ear). Returns whether the length was kept.
bool clear_fallback(const ScalpContact& scalp, const ScalpContact::StepPoses& end_poses, const Eigen::Vector3d& parent,
                    const Eigen::Vector3d& start, double length_m, const Eigen::Vector3d& surface,
                    const Eigen::Vector3d& n, Eigen::Vector3d& x) {
  const Eigen::Vector3d d = (x - start).normalized();
  Eigen::Vector3d out = x, back = x;
  put_outside(surface, n, out, true), put_outside(surface, n, back);
  const Eigen::Vector3d along = start + std::max(0.0, (surface - start).norm() - kSkin_m) * d;
  Eigen::Vector3d s2, n2;
  const auto take_if_clear = [&](const Eigen::Vector3d& c) {
    if (scalp.reached(end_poses, start, c, s2, n2)) return false;
    x = c;
    return true;
  };
  // A direction of no length names no point at rest length (`along` is the parent itself when the
  // parent is within a skin of the surface): it is passed over, not taken as the parent.
  const auto at_length_if_clear = [&](const Eigen::Vector3d& dir) {
    return dir.norm() > 0 && take_if_clear(parent + length_m * dir.normalized());
  };
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(out - parent), Eigen::Vector3d(back - parent),
                                     Eigen::Vector3d(along - parent), Eigen::Vector3d(d + n), n})
    if (at_length_if_clear(dir)) return true;
  static const std::array<Eigen::Vector3d, 26> kAround = [] {
    std::array<Eigen::Vector3d, 26> a;
    int k = 0;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int l = -1; l <= 1; ++l)
          if (i || j || l) a[size_t(k++)] = Eigen::Vector3d(i, j, l).normalized();
    return a;
  }();
  std::array<Eigen::Vector3d, 26> around = kAround;
  std::sort(around.begin(), around.end(), [&](const auto& a, const auto& b) { return a.dot(d) > b.dot(d); });
  for (const Eigen::Vector3d& dir : around)
    if (at_length_if_clear(dir)) return true;
  std::array<Eigen::Vector3d, 3> shorter = {out, back, along};
  const auto error = [&](const Eigen::Vector3d& y) { return std::abs((y - parent).norm() - length_m); };
  std::sort(shorter.begin(), shorter.end(), [&](const auto& a, const auto& b) { return error(a) < error(b); });
  for (const Eigen::Vector3d& c : shorter)
    if (take_if_clear(c)) return false;
  x = start;
  return false;
}

}  // namespace

int keep_outside_at_length(const ScalpContact& scalp, const ScalpContact::StepPoses& end_poses,
                           const Eigen::Vector3d& parent, double length_m, Eigen::Vector3d& x,
                           const Eigen::Vector3d* from) {
  const Eigen::Vector3d& start = from ? *from : parent;
  constexpr int kMaxTurns = 8;
  Eigen::Vector3d surface, n;
  int turns = 0;
  while (scalp.reached(end_poses, start, x, surface, n)) {
    // A turn that leaves x where it is would meet the same contact again: fall back at once.
    if (turns == kMaxTurns || !turn_onto_plane(parent, length_m, surface, n, x))
      return clear_fallback(scalp, end_poses, parent, start, length_m, surface, n, x) ? 1 : 2;
    ++turns;
  }
  return turns > 0 ? 1 : 0;
}

int project_out_of_scalp(HairState& s, const std::vector<Eigen::Vector3d>& x_prev, const HairPhysics& p,
                         const ScalpContact& scalp, const Eigen::Isometry3d& pose0, const Eigen::Isometry3d& pose1) {
  if (scalp.method() == ScalpMethod::none) return 0;
  const ScalpContact::StepPoses poses(pose0, pose1);
  int touched = 0;
  for (size_t i = 0; i < s.x.size(); ++i)
    if (!s.is_root(i) && push_out_of_scalp(scalp, poses, p, x_prev[i], s.x[i], &s.v[i])) ++touched;
  return touched;
}

}  // namespace hairlod
