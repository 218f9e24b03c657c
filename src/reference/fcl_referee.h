#pragma once
// FCL 0.7 as a referee, behind plain structs (no FCL type leaks out).
// DESIGN.md: FCL's MPR and GJK work with absolute tolerances, so every query
// is translated to put its box (or first segment, or the scalp's centre) at
// the origin and scaled from metres to millimetres before FCL sees it; FCL
// has no segment shape, so a segment is a Capsule of radius 0 (length |b-a|,
// along z, rotated by a normalised quaternion onto b - a).
#include <memory>
#include <vector>

#include "collision/hair_broad_phase.h"
#include "collision/point_scalp.h"
#include "collision/segment_box.h"
#include "collision/segment_segment.h"

namespace hairlod::fcl_ref {

// fcl::collide(Capsule(0, L), Box); a zero-length segment becomes a Sphere of
// radius 0. A box with a side of 0 (a rectangle, a segment, a point) is a
// Box with that side 0. Throws Error for non-finite input or min > max.
bool segment_intersects_box(const Segment3& s, const Box3& box);

// The same FCL query in the caller's frame and metres, without centring or
// scaling: not a referee, only the study's measure of what centring buys.
bool segment_intersects_box_unscaled(const Segment3& s, const Box3& box);

// fcl::distance(Capsule(0), Capsule(0)): FCL's exact capsule-capsule routine.
SegmentDistance segment_distance(const Segment3& a, const Segment3& b);

// The scalp as fcl::BVHModel<OBBRSS> (millimetres, centred on the scalp's
// bounding box, built once); a point query is fcl::distance from a Sphere of
// radius 0 to it, giving the nearest face; FCL's hit is the paper's shell rule
// applied to that nearest face only (in metres, on the original vertices).
// FCL 0.7 cannot take that distance for a point on a triangle (it reads an
// uninitialised value), so a collide probe of radius 1 nm runs first and, if
// it touches faces, the shell rule is applied to each of them instead, the
// nearest plane winning. Where shells of neighbouring faces overlap or leave
// gaps (creases, edges) this can differ from the exact union of shells: that
// is part of what the study reports. Throws Error for an empty scalp or a
// non-finite vertex or query.
class FclScalp {
 public:
  FclScalp(const TriMesh& scalp, const ShellParams& shell);
  ~FclScalp();
  FclScalp(FclScalp&&) noexcept;
  PointHit query(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// fcl::DynamicAABBTreeCollisionManager over one Sphere of radius tolerance/2
// per mass (millimetres, centred on the masses' bounding box); pairs on
// different strands whose spheres' AABBs overlap, then the |p_i - p_j| <=
// tolerance check on the original doubles. Sorted as close_pairs() returns them.
std::vector<ClosePair> close_pairs(const StrandSet& strands, double tolerance_m);

}  // namespace hairlod::fcl_ref
