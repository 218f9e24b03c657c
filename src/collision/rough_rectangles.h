#pragma once
// The paper's "rough bounding rectangles" (section 2.1): where the scalp is
// sparse, a group of neighbouring triangles is treated as one planar
// rectangle. Here the triangles are grouped by the same centre-of-gravity
// splits as the paper's binary search until a group has at most
// `faces_per_rectangle` faces; each group becomes the rectangle in its
// least-squares plane (area-weighted normal through the area centroid)
// bounding its vertices' projections along its principal axes. A mass hits a
// rectangle when it is in the rectangle's shell (-thickness <= s <=
// tolerance from its plane) and inside its four edge planes. Approximate by
// design: the error against the exact per-triangle test is measured.
#include <memory>

#include "collision/point_scalp.h"

namespace hairlod {

struct RoughRectangleParams {
  int faces_per_rectangle = 16;  // the most faces in one group; >= 1, else hairlod::Error
};

class RoughRectangleCollider {
 public:
  RoughRectangleCollider(const TriMesh& scalp, const ShellParams& shell, const RoughRectangleParams& params = {});
  ~RoughRectangleCollider();
  RoughRectangleCollider(RoughRectangleCollider&&) noexcept;
  // Of the rectangles hit, the one whose plane is nearest (ties: the lower
  // rectangle). face: of that rectangle's group, the face whose three edge
  // planes hold p (the paper's step 2), else the face with the nearest
  // centroid; closest, normal and depth are the rectangle's.
  PointHit query(const Eigen::Vector3d& p) const;
  int rectangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hairlod
