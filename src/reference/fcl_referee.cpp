#include "reference/fcl_referee.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "core/error.h"

namespace hairlod::fcl_ref {
namespace {

// FCL's tolerances are absolute (MPR stops at gjk_tolerance = 1e-6, capsule
// and triangle routines compare against eps^(7/8) ~ 2e-14): in millimetres a
// 1-5 cm hair box is 10-50 units, so they mean 1 nm and 1e-17 m.
constexpr double kMmPerM = 1000.0;

// Radius of the probe sphere that looks for faces the point lies on (FclScalp):
// FCL's gjk tolerance, 1e-6 mm = 1 nm. See FclScalp::query.
constexpr double kTouchRadiusMm = 1e-6;

void require_finite(const Eigen::Vector3d& p, const char* what) {
  if (!p.allFinite()) throw Error(std::string("fcl_ref: ") + what + " has a non-finite coordinate");
}

void require_box(const Box3& box) {
  require_finite(box.min, "box.min");
  require_finite(box.max, "box.max");
  if ((box.min.array() > box.max.array()).any()) throw Error("fcl_ref: box.min > box.max");
}

// Pose of FCL's Capsule (centred, along local z) for the segment a -> b,
// a != b: the midpoint, and the unit quaternion taking z to d = (b - a)/|b - a|.
// q = (1 + z.d, z x d) normalised; 1 + d.z is written as (dx^2 + dy^2)/(1 - dz)
// when dz < 0 so it keeps its digits near d = -z, and d = -z exactly (q = 0)
// is the half-turn about x.
fcl::Transform3d segment_pose(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = (b - a).normalized();
  const double w = d.z() >= 0 ? 1 + d.z() : (d.x() * d.x() + d.y() * d.y()) / (1 - d.z());
  Eigen::Quaterniond q(w, -d.y(), d.x(), 0);
  if (q.squaredNorm() == 0) q = Eigen::Quaterniond(0, 1, 0, 0);
  q.normalize();
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = q.toRotationMatrix();
  tf.translation() = 0.5 * (a + b);
  return tf;
}

fcl::Transform3d at(const Eigen::Vector3d& p) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = p;
  return tf;
}

// A segment in FCL's frame as a geometry and its pose: Capsule(0, L), or
// Sphere(0) when the ends coincide (FCL accepts radius 0 for both: its
// sphere-box and sphere-capsule routines are exact clamps, the capsule's
// support function scales a normalised direction by 0).
struct SegmentShape {
  fcl::Capsuled capsule{0, 0};
  fcl::Sphered point{0};
  fcl::Transform3d tf;
  bool is_point;
  SegmentShape(const Eigen::Vector3d& a, const Eigen::Vector3d& b) : is_point(a == b) {
    if (is_point) {
      tf = at(a);
    } else {
      capsule.lz = (b - a).norm();
      tf = segment_pose(a, b);
    }
  }
  const fcl::CollisionGeometryd* geometry() const {
    return is_point ? static_cast<const fcl::CollisionGeometryd*>(&point) : &capsule;
  }
};

// fcl::collide of segment a-b and a box of `size` centred at `centre`, all in
// one frame (whatever the caller chose).
bool collide_segment_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& centre,
                         const Eigen::Vector3d& size) {
  const SegmentShape seg(a, b);
  const fcl::Boxd fbox(size);
  fcl::CollisionRequestd request;  // one contact, no contact data, gjk_tolerance 1e-6 (mm in our frame)
  fcl::CollisionResultd result;
  fcl::collide(seg.geometry(), seg.tf, &fbox, at(centre), request, result);
  return result.isCollision();
}

// Parameter of the point of segment [a, b] nearest to p, clamped to [0, 1].
double parameter_on(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  return dd > 0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
}

}  // namespace

bool segment_intersects_box(const Segment3& s, const Box3& box) {
  require_finite(s.a, "segment.a");
  require_finite(s.b, "segment.b");
  require_box(box);
  const Eigen::Vector3d c = 0.5 * (box.min + box.max);
  return collide_segment_box((s.a - c) * kMmPerM, (s.b - c) * kMmPerM, Eigen::Vector3d::Zero(),
                             (box.max - box.min) * kMmPerM);
}

bool segment_intersects_box_unscaled(const Segment3& s, const Box3& box) {
  require_finite(s.a, "segment.a");
  require_finite(s.b, "segment.b");
  require_box(box);
  return collide_segment_box(s.a, s.b, 0.5 * (box.min + box.max), box.max - box.min);
}

SegmentDistance segment_distance(const Segment3& a, const Segment3& b) {
  for (const auto* p : {&a.a, &a.b, &b.a, &b.b}) require_finite(*p, "segment end");
  const Eigen::Vector3d c = 0.5 * (a.a + a.b);
  const Eigen::Vector3d a0 = (a.a - c) * kMmPerM, a1 = (a.b - c) * kMmPerM;
  const Eigen::Vector3d b0 = (b.a - c) * kMmPerM, b1 = (b.b - c) * kMmPerM;
  const SegmentShape sa(a0, a1), sb(b0, b1);

  fcl::DistanceRequestd request(true);  // enable_nearest_points; unsigned distance
  fcl::DistanceResultd result;
  fcl::distance(sa.geometry(), sa.tf, sb.geometry(), sb.tf, request, result);

  Eigen::Vector3d pa = result.nearest_points[0], pb = result.nearest_points[1];
  double d_mm = result.min_distance;
  if (d_mm < 0) {
    // FCL's sphere-capsule and sphere-sphere distances return -1 and no points
    // when the shapes touch, which for radius 0 means the point lies on the
    // other segment (or on the other point): that point is both witnesses.
    pa = pb = sa.is_point ? a0 : b0;
    d_mm = 0;
  }
  SegmentDistance out;
  out.distance = d_mm / kMmPerM;
  out.s = parameter_on(pa, a0, a1);
  out.t = parameter_on(pb, b0, b1);
  out.pa = c + pa / kMmPerM;
  out.pb = c + pb / kMmPerM;
  return out;
}

// ---------------------------------------------------------------------------

struct FclScalp::Impl {
  TriMesh mesh;  // original vertices (metres), for the shell rule
  ShellParams shell;
  Eigen::Vector3d centre;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> model;

  Eigen::Vector3d to_mm(const Eigen::Vector3d& p) const { return (p - centre) * kMmPerM; }

  // FCL 0.7 swaps a shape-mesh query to mesh-shape internally, so the
  // triangle comes back in b1 (with o1 = the mesh) whatever the argument
  // order; read it from whichever side holds the mesh.
  template <class R>
  int face_of(const R& r) const {
    return static_cast<int>(r.o1 == model.get() ? r.b1 : r.b2);
  }

  // The paper's shell rule on face f only (point_scalp.h), in metres; s and
  // the edge tests are taken relative to a vertex so large offsets cancel first.
  PointHit shell_test(int f, const Eigen::Vector3d& p) const {
    const Eigen::Vector3d v[3] = {mesh.vertices[mesh.faces[f][0]], mesh.vertices[mesh.faces[f][1]],
                                  mesh.vertices[mesh.faces[f][2]]};
    const Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]).normalized();
    const double s = n.dot(p - v[0]);
    if (!(s >= -shell.thickness_m && s <= shell.tolerance_m)) return {};  // also rejects a NaN normal
    for (int k = 0; k < 3; ++k)
      if (n.cross(v[(k + 1) % 3] - v[k]).dot(p - v[k]) < 0) return {};
    return {true, f, p - s * n, n, -s};
  }
};

FclScalp::FclScalp(const TriMesh& scalp, const ShellParams& shell) : impl_(std::make_unique<Impl>()) {
  if (scalp.faces.empty()) throw Error("fcl_ref::FclScalp: the scalp has no faces");
  for (const auto& v : scalp.vertices) require_finite(v, "scalp vertex");
  for (const auto& f : scalp.faces)
    if (f.minCoeff() < 0 || f.maxCoeff() >= static_cast<int>(scalp.vertices.size()))
      throw Error("fcl_ref::FclScalp: a face indexes a missing vertex");
  Impl& im = *impl_;
  im.mesh.vertices = scalp.vertices;
  im.mesh.faces = scalp.faces;
  im.shell = shell;
  const Bounds3 b = bounds(scalp.vertices);
  im.centre = 0.5 * (b.min + b.max);

  std::vector<fcl::Vector3d> vertices;
  vertices.reserve(scalp.vertices.size());
  for (const auto& v : scalp.vertices) vertices.push_back(im.to_mm(v));
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(scalp.faces.size());
  for (const auto& f : scalp.faces) triangles.emplace_back(f[0], f[1], f[2]);
  im.model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  if (im.model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size())) != fcl::BVH_OK ||
      im.model->addSubModel(vertices, triangles) != fcl::BVH_OK || im.model->endModel() != fcl::BVH_OK)
    throw Error("fcl_ref::FclScalp: FCL could not build the BVH of the scalp");
}

FclScalp::~FclScalp() = default;
FclScalp::FclScalp(FclScalp&&) noexcept = default;

// Two FCL queries, because FCL 0.7 cannot take the distance from a point that
// lies on a triangle: sphereTriangleDistance returns false without setting
// the distance or the witnesses when |p - triangle| <= radius, and the mesh
// traversal passes those uninitialised values to DistanceResult::update (a
// point on a face came back at "distance 6.9e-310" with garbage witnesses).
// So first fcl::collide with a Sphere of radius kTouchRadiusMm (1 nm; with
// radius 0 FCL's sphere-triangle test would only catch points whose computed
// plane distance is below machine epsilon): every face it touches is nearest
// to within 1 nm, and the shell rule is applied to each, the nearest plane
// winning as in PointScalpCollider. Only when no face is within 1 nm does
// fcl::distance run, with a Sphere of radius 0 (safe then: no triangle is at
// distance 0).
PointHit FclScalp::query(const Eigen::Vector3d& p) const {
  require_finite(p, "query point");
  const Impl& im = *impl_;
  const fcl::Transform3d tf = at(im.to_mm(p));
  const fcl::Transform3d identity = fcl::Transform3d::Identity();

  const fcl::Sphered probe(kTouchRadiusMm);
  fcl::CollisionRequestd touch_request;
  touch_request.num_max_contacts = im.mesh.faces.size();
  fcl::CollisionResultd touch;
  fcl::collide(im.model.get(), identity, &probe, tf, touch_request, touch);
  if (touch.isCollision()) {
    PointHit best;
    for (std::size_t i = 0; i < touch.numContacts(); ++i) {
      const int f = im.face_of(touch.getContact(i));
      const PointHit h = im.shell_test(f, p);
      if (!h.hit) continue;
      if (!best.hit || std::abs(h.depth) < std::abs(best.depth) ||
          (std::abs(h.depth) == std::abs(best.depth) && f < best.face))
        best = h;
    }
    return best;
  }

  const fcl::Sphered point(0);
  fcl::DistanceRequestd request(true);  // nearest points; exact traversal (rel_err = abs_err = 0)
  fcl::DistanceResultd result;
  fcl::distance(im.model.get(), identity, &point, tf, request, result);
  return im.shell_test(im.face_of(result), p);
}

// ---------------------------------------------------------------------------

namespace {

struct PairCollector {
  int masses_per_strand = 0;
  std::vector<ClosePair> candidates;
};

// Broad phase only: the manager calls this for every pair of overlapping
// AABBs; keep pairs on different strands, the exact distance test follows.
bool collect_pair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* c = static_cast<PairCollector*>(data);
  const int i = *static_cast<const int*>(o1->getUserData());
  const int j = *static_cast<const int*>(o2->getUserData());
  if (i / c->masses_per_strand != j / c->masses_per_strand) c->candidates.push_back({std::min(i, j), std::max(i, j)});
  return false;  // never stop early
}

}  // namespace

std::vector<ClosePair> close_pairs(const StrandSet& strands, double tolerance_m) {
  if (!(tolerance_m >= 0) || !std::isfinite(tolerance_m)) throw Error("fcl_ref::close_pairs: bad tolerance");
  if (strands.positions.empty()) return {};
  if (strands.masses_per_strand <= 0 || strands.positions.size() % strands.masses_per_strand != 0)
    throw Error("fcl_ref::close_pairs: positions are not whole strands of masses_per_strand masses");
  for (const auto& p : strands.positions) require_finite(p, "mass position");

  const Bounds3 b = bounds(strands.positions);
  const Eigen::Vector3d centre = 0.5 * (b.min + b.max);
  // Radius tolerance/2, padded by one part in 1e9 so that rounding into the
  // millimetre frame never separates the AABBs of a pair exactly at the
  // tolerance; the exact test below removes any extra candidate.
  auto sphere = std::make_shared<fcl::Sphered>(0.5 * tolerance_m * kMmPerM * (1 + 1e-9));
  const int n = static_cast<int>(strands.positions.size());
  std::vector<int> index(n);
  std::vector<fcl::CollisionObjectd> objects;
  objects.reserve(n);
  std::vector<fcl::CollisionObjectd*> pointers;
  pointers.reserve(n);
  for (int i = 0; i < n; ++i) {
    index[i] = i;
    objects.emplace_back(sphere, at((strands.positions[i] - centre) * kMmPerM));
    objects.back().setUserData(&index[i]);
    pointers.push_back(&objects.back());
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(pointers);
  manager.setup();
  PairCollector collector{strands.masses_per_strand, {}};
  manager.collide(&collector, collect_pair);

  std::vector<ClosePair> pairs;
  const double tol2 = tolerance_m * tolerance_m;
  for (const ClosePair& c : collector.candidates)
    if ((strands.positions[c.i] - strands.positions[c.j]).squaredNorm() <= tol2) pairs.push_back(c);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace hairlod::fcl_ref
