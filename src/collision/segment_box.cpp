#include "collision/segment_box.h"

#include <algorithm>

namespace hairlod {

bool segment_intersects_box(const Segment3& s, const Box3& box) {
  // Parameter interval [t0, t1] of s(t) = a + t (b - a) inside every slab.
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    const double a = s.a[k], d = s.b[k] - s.a[k];
    if (d == 0) {  // parallel to the slab: inside it or not at all
      if (a < box.min[k] || a > box.max[k]) return false;
      continue;
    }
    double lo = (box.min[k] - a) / d, hi = (box.max[k] - a) / d;
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace hairlod
