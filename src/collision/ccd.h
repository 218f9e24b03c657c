#pragma once
// Continuous collision of linearly moving primitives, every vertex with its
// own start (t = 0) and end (t = 1) position: a vertex against a triangle,
// and an edge against an edge. Inclusion-based, after Wang et al. 2021
// ("A Large Scale Benchmark and an Inclusion-Based Algorithm for Continuous
// Collision Detection", Tight-Inclusion): the gap between the two points
// the primitives' parameters name,
//   vertex-face  F(t, u, v) = p(t) - a(t) - u (b(t) - a(t)) - v (c(t) - a(t)),
//                u, v >= 0, u + v <= 1
//   edge-edge    F(t, u, v) = a0(t) + u (a1(t) - a0(t)) - b0(t) - v (b1(t) - b0(t)),
//                u, v in [0, 1]
// is multilinear in (t, u, v), so its values over a box of parameters lie
// in the convex hull of its values at the box's 8 corners. A box whose
// corner values all lie beyond +-(separation + rounding bound) on one axis
// holds no contact and is dropped; the others are split, earliest time
// first (and of one time the most split first), until one is smaller than
// the tolerance in its image or has a corner within the tolerance (and the
// separation) of zero on every axis, or Krawczyk's test proves a zero of F
// in it (each is a contact, reported at that box's earliest time), or none
// is left.
//
// The guarantee, for the double-precision input as given:
//   - no false negatives: if the primitives come within `separation_m`
//     (Euclidean) at some t in [0, 1], the answer is a contact. Corner
//     values are computed in doubles; every comparison is widened by a
//     bound on their rounding error (128 units in the last place of the
//     largest input coordinate on that axis: the evaluation takes about 30
//     roundings, each at most half an ulp of values up to 4x that
//     coordinate), and hairlod_collision is compiled without FMA
//     contraction, so that bound holds;
//   - a false positive only within a stated distance: a contact is
//     reported only if at some t in [0, 1] the primitives come within
//     sqrt(3) (separation_m + tolerance_m + rounding bound) of each other
//     (the accepted box's image, or its corner, is within that of zero on
//     every axis), or
//     where Krawczyk's test, computed in doubles, finds a zero: it asks the
//     Newton image inside the box by 1/64 of it and the Jacobian's condition
//     under 1e8, so its rounding (about 1e-8 of the box) cannot change it;
//     with exact_corners (the default) a box is dropped whenever its exact
//     corner values all lie beyond the separation on one axis, so the
//     rounding bound no longer keeps boxes of a near miss alive;
//   - toi_s: a time no later than the first contact, within the accepted
//     box's width in t of it (a box proven by Krawczyk's test can be wide);
//   - a query that needs more than max_boxes boxes stops and answers
//     contact (conservative), counted in CcdResult::capped.
// Filters first: the swept primitives' bounding boxes, grown by the
// separation and the rounding bound; then the coplanarity cubic (a contact
// needs the four points coplanar, within the separation nearly so): only the
// times where its Bernstein form, with a bound on its rounding, may vanish
// start boxes. Exact corners run on a box about to be accepted and every
// 24 splits, not on every box (each costs about a microsecond).
#include <Eigen/Core>

namespace hairlod {

// Positions at t = 0 and t = 1.
struct MovingPoint {
  Eigen::Vector3d t0 = Eigen::Vector3d::Zero(), t1 = Eigen::Vector3d::Zero();
};

struct VertexFaceQuery {
  MovingPoint p, a, b, c;  // the vertex and the triangle's corners
};

struct EdgeEdgeQuery {
  MovingPoint a0, a1, b0, b1;  // edge a, edge b
};

struct CcdParams {
  double separation_m = 0;    // a gap this small (Euclidean) counts as contact
  double tolerance_m = 1e-6;  // the accepted box's image size, or its corner's reach per axis (the false positives' distance)
  long max_boxes = 10000;     // then contact is answered (unproven, counted in CcdResult::capped)
  // A box that only the rounding bound keeps is decided from its corners' exact values (exact
  // expansion arithmetic on the doubles); false: kept, as Tight-Inclusion does (the baseline).
  bool exact_corners = true;
};

struct CcdResult {
  bool contact = false;
  double toi_s = 1;     // at or before the first contact (in the query's time, [0, 1])
  long boxes = 0;       // parameter boxes evaluated
  bool capped = false;  // max_boxes reached: contact answered without proof
};

CcdResult vertex_face_ccd(const VertexFaceQuery& q, const CcdParams& p = {});
CcdResult edge_edge_ccd(const EdgeEdgeQuery& q, const CcdParams& p = {});

}  // namespace hairlod
