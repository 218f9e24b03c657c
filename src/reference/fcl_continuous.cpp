#include "reference/fcl_continuous.h"

#include <array>
#include <fcl/fcl.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>
#include <memory>

namespace hairlod::fcl_ref {
namespace {

using V = fcl::Vector3d;
using Intersect = fcl::detail::Intersect<double>;

// One primitive as a triangle of three moving points (repeated for a point or an edge).
using Triangle = std::array<MovingPoint, 3>;

// The common displacement of the triangle's vertices, if they share one exactly.
bool rigid(const Triangle& tri, V& d) {
  d = tri[0].t1 - tri[0].t0;
  for (const MovingPoint& m : tri)
    if (m.t1 - m.t0 != d) return false;
  return true;
}

std::shared_ptr<fcl::BVHModel<fcl::RSSd>> model_at_start(const Triangle& tri) {
  auto m = std::make_shared<fcl::BVHModel<fcl::RSSd>>();
  m->beginModel(1, 3);
  m->addTriangle(tri[0].t0, tri[1].t0, tri[2].t0);
  m->endModel();
  return m;
}

FclCcdAnswer conservative_advancement(const Triangle& a, const Triangle& b) {
  FclCcdAnswer r;
  V da, db;
  if (!rigid(a, da) || !rigid(b, db)) {
    r.fits = false;
    return r;
  }
  const auto ma = model_at_start(a), mb = model_at_start(b);
  fcl::Transform3d start = fcl::Transform3d::Identity(), end_a = start, end_b = start;
  end_a.translation() = da, end_b.translation() = db;
  fcl::TranslationMotion<double> motion_a(start, end_a), motion_b(start, end_b);
  fcl::ContinuousCollisionRequestd request;
  request.ccd_solver_type = fcl::CCDC_CONSERVATIVE_ADVANCEMENT;
  request.ccd_motion_type = fcl::CCDM_TRANS;
  fcl::ContinuousCollisionResultd result;
  fcl::continuousCollide(ma.get(), &motion_a, mb.get(), &motion_b, request, result);
  r.contact = result.is_collide, r.toi_s = result.time_of_contact;
  return r;
}

}  // namespace

FclCcdAnswer vertex_face_polynomial(const VertexFaceQuery& q) {
  FclCcdAnswer r;
  V at;
  r.contact = Intersect::intersect_VF(q.a.t0, q.b.t0, q.c.t0, q.p.t0, q.a.t1, q.b.t1, q.c.t1, q.p.t1, &r.toi_s, &at);
  return r;
}

FclCcdAnswer edge_edge_polynomial(const EdgeEdgeQuery& q) {
  FclCcdAnswer r;
  V at;
  r.contact = Intersect::intersect_EE(q.a0.t0, q.a1.t0, q.b0.t0, q.b1.t0, q.a0.t1, q.a1.t1, q.b0.t1, q.b1.t1, &r.toi_s, &at);
  return r;
}

FclCcdAnswer vertex_face_conservative_advancement(const VertexFaceQuery& q) {
  return conservative_advancement({q.a, q.b, q.c}, {q.p, q.p, q.p});
}

FclCcdAnswer edge_edge_conservative_advancement(const EdgeEdgeQuery& q) {
  return conservative_advancement({q.a0, q.a1, q.a1}, {q.b0, q.b1, q.b1});
}

}  // namespace hairlod::fcl_ref
