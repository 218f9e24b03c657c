#pragma once
// Closest points between two hair segments (Ericson, Real-Time Collision
// Detection, 5.1.9), robust for parallel, collinear and zero-length segments
// and, unlike the textbook form, for near-parallel ones: the distance is
// within a few ulps of the segments' size of the exact one (tested against
// CGAL), also 10 km from the origin. A zero-length segment is a point (its
// parameter is 0); for parallel overlapping segments any closest pair may
// be returned.
#include "collision/segment_box.h"

namespace hairlod {

struct SegmentDistance {
  double distance = 0;               // |pa - pb|
  double s = 0, t = 0;               // pa = a.a + s (a.b - a.a), pb = b.a + t (b.b - b.a), in [0, 1]
  Eigen::Vector3d pa = Eigen::Vector3d::Zero(), pb = Eigen::Vector3d::Zero();
};

SegmentDistance segment_distance(const Segment3& a, const Segment3& b);

}  // namespace hairlod
