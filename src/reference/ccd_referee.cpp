#include "reference/ccd_referee.h"

#include <string>

#include <ccd/ccd.h>

#include "core/error.h"

namespace hairlod::ccd_ref {
namespace {

constexpr double kMmPerM = 1000.0;

// Both shapes in the millimetre frame centred on the box.
struct CcdSegment {
  Eigen::Vector3d a, b;
};
struct CcdBox {
  Eigen::Vector3d half;  // half extents; the box is [-half, half]
};

Eigen::Vector3d vec(const ccd_vec3_t* v) { return {v->v[0], v->v[1], v->v[2]}; }
void set(ccd_vec3_t* out, const Eigen::Vector3d& p) { ccdVec3Set(out, p.x(), p.y(), p.z()); }

// Support of a segment: the endpoint farthest along dir (ties to a).
void support_segment(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* s = static_cast<const CcdSegment*>(obj);
  const Eigen::Vector3d d = vec(dir);
  set(out, d.dot(s->a) >= d.dot(s->b) ? s->a : s->b);
}

// Support of a box: the corner chosen by the sign of each component of dir
// (0 picks +, so the answer is always a corner, as FCL's supportBox does).
void support_box(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* b = static_cast<const CcdBox*>(obj);
  const Eigen::Vector3d d = vec(dir);
  set(out, {d.x() >= 0 ? b->half.x() : -b->half.x(), d.y() >= 0 ? b->half.y() : -b->half.y(),
            d.z() >= 0 ? b->half.z() : -b->half.z()});
}

void require_finite(const Eigen::Vector3d& p, const char* what) {
  if (!p.allFinite()) throw Error(std::string("ccd_ref: ") + what + " has a non-finite coordinate");
}

}  // namespace

// GJK rather than MPR: FCL's Capsule-Box already is libccd's MPR (with its
// gjk_tolerance as mpr_tolerance), so MPR here would be the same algorithm a
// second time. libccd's boolean GJK takes no tolerance: it stops on an exact
// sign test (support point not past the origin), and its only thresholds are
// CCD_EPS = DBL_EPSILON on squared lengths (origin on a simplex triangle, a
// degenerate simplex). That squared distance is computed as an expanded
// quadratic form whose rounding is ~|v|^2 eps (~1e-12 mm^2 for 50 mm
// coordinates), so GJK can report contact up to ~1e-9 m from touching; the
// tests measure exactly that (false hits whose exact answer flips within 1e-9 m).
bool segment_intersects_box(const Segment3& s, const Box3& box) {
  require_finite(s.a, "segment.a");
  require_finite(s.b, "segment.b");
  require_finite(box.min, "box.min");
  require_finite(box.max, "box.max");
  if ((box.min.array() > box.max.array()).any()) throw Error("ccd_ref: box.min > box.max");

  const Eigen::Vector3d c = 0.5 * (box.min + box.max);
  const CcdSegment seg{(s.a - c) * kMmPerM, (s.b - c) * kMmPerM};
  const CcdBox cbox{0.5 * (box.max - box.min) * kMmPerM};

  ccd_t ccd;
  CCD_INIT(&ccd);  // first_dir = ccdFirstDirDefault, (1, 0, 0)
  ccd.support1 = support_segment;
  ccd.support2 = support_box;
  // Boolean GJK on a segment and a box: the Minkowski difference has at most
  // 16 vertices, so a terminating run needs few iterations; 100 only stops a
  // cycle near touching, and running out counts as "no intersection".
  ccd.max_iterations = 100;
  // Unused by ccdGJKIntersect (EPA, MPR and distance queries only); set to
  // FCL's gjk_tolerance in this frame (1e-6 mm) so nothing relies on defaults.
  ccd.epa_tolerance = 1e-6;
  ccd.mpr_tolerance = 1e-6;
  ccd.dist_tolerance = 1e-6;
  return ccdGJKIntersect(&seg, &cbox, &ccd) != 0;
}

}  // namespace hairlod::ccd_ref
