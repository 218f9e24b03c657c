#pragma once
// FCL 0.7's continuous collision on single primitive pairs, the CCD
// benchmark's peer (ccd-benchmark). Two of its modes:
//   - polynomial: fcl::detail::Intersect::intersect_VF / intersect_EE, the
//     primitive test of FCL's mesh CCD (CCDC_POLYNOMIAL_SOLVER): the
//     coplanarity cubic's roots, then an inside test at each, Newton-refined.
//     It takes every vertex's own start and end, so every query fits.
//   - conservative advancement: fcl::continuousCollide with
//     CCDC_CONSERVATIVE_ADVANCEMENT, each primitive a BVHModel<RSS> moving by
//     a TranslationMotion (the only motion continuousCollide gives a mesh).
//     A query fits only where each primitive translates rigidly (all its
//     vertices move by the same vector, exactly); `fits` says so, and no
//     answer is computed otherwise.
// A point is the degenerate triangle (p, p, p), an edge (a0, a1, a1): their
// extra features touch only where the real ones do.
#include "collision/ccd.h"

namespace hairlod::fcl_ref {

struct FclCcdAnswer {
  bool fits = true;  // the query is representable in this mode
  bool contact = false;
  double toi_s = 1;
};

FclCcdAnswer vertex_face_polynomial(const VertexFaceQuery& q);
FclCcdAnswer edge_edge_polynomial(const EdgeEdgeQuery& q);
FclCcdAnswer vertex_face_conservative_advancement(const VertexFaceQuery& q);
FclCcdAnswer edge_edge_conservative_advancement(const EdgeEdgeQuery& q);

}  // namespace hairlod::fcl_ref
