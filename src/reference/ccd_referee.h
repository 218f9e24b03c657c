#pragma once
// libccd directly, a second opinion on segment-box: GJK intersection
// (ccdGJKIntersect) with exact support functions for a segment (the endpoint
// farthest along the direction) and a box (the corner farthest along it),
// in the same millimetre frame centred on the box as the FCL referee.
#include "collision/segment_box.h"

namespace hairlod::ccd_ref {

bool segment_intersects_box(const Segment3& s, const Box3& box);

}  // namespace hairlod::ccd_ref
