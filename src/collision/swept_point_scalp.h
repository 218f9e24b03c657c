#pragma once
// Continuous (swept) mass against scalp triangles: the path from the previous
// position p0 to the new one p1 is tested against every triangle the broad
// phase offers, so a fast mass cannot step through the thin scalp between frames.
// A path hits when it crosses or touches a triangle, or when its end lies in
// a triangle's shell (point_scalp.h), so it never answers less than the
// discrete test at p1. The first contact along the path is reported (ties:
// the lower face); with no crossing, a shell hit at p1 is reported with t = 1
// and the face PointScalpCollider would name (same arithmetic,
// triangle_planes.h). Narrow phase: segment_triangle.h (orientation tests,
// watertight across shared edges; its rounding band against exact CGAL is
// measured in tests/src/collision/test_swept_point_scalp.cpp). No allocation
// per query.
#include <memory>

#include "collision/point_scalp.h"

namespace hairlod {

struct SweptHit {
  bool hit = false;
  int face = -1;
  double t = 1;  // contact at p0 + t (p1 - p0), t in [0, 1]
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // the contact point on the triangle (or the shell hit's projection)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // the face's outward unit normal
};

// Two broad phases over the faces' shells, one answer:
//   face_grid  a uniform grid of face lists (face_grid.h): the segment's box
//              meets a few cells; the default
//   box_tree   a box tree (box_tree.h), searched depth first, earlier boxes
//              first, pruned by the earliest crossing
enum class SweptBroadPhase { face_grid, box_tree };

class SweptPointScalpCollider {
 public:
  SweptPointScalpCollider(const TriMesh& scalp, const ShellParams& shell,
                          SweptBroadPhase broad = SweptBroadPhase::face_grid);
  ~SweptPointScalpCollider();
  SweptPointScalpCollider(SweptPointScalpCollider&&) noexcept;
  SweptHit query(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hairlod
