#pragma once
// Hair segment against axis-aligned box (the paper's per-strand bounding
// boxes): the slab method (Kay and Kajiya 1986). Touching counts as
// intersecting; a zero-length segment is a point; a zero-extent box is a point
// or a rectangle. Exact in the sense that every comparison is of the inputs
// or of one division per axis; the exact referee (reference/exact_cgal.h)
// bounds where rounding can flip the answer.
#include <Eigen/Core>

namespace hairlod {

struct Segment3 {
  Eigen::Vector3d a, b;
};

struct Box3 {
  Eigen::Vector3d min, max;  // min <= max componentwise
};

bool segment_intersects_box(const Segment3& s, const Box3& box);

}  // namespace hairlod
