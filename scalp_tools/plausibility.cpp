#include "scalp_tools/plausibility.h"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "geometry/closest_on_triangle.h"
#include "geometry/triangle_quality.h"

namespace hairlod {
namespace {

struct FaceLandmarks {
  Eigen::Vector3d nose, eye[2];
  bool have_nose = false, have_eye[2] = {false, false};
};

// Points of the midline section (the plane x = crown.x cutting the faces),
// every `step` along each cut segment.
std::vector<Eigen::Vector3d> midline_section(const TriMesh& head, double x0, double step) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& t : head.faces) {
    Eigen::Vector3d ends[2];
    int n = 0;
    for (int k = 0; k < 3 && n < 2; ++k) {
      const Eigen::Vector3d &a = head.vertices[t[k]], &b = head.vertices[t[(k + 1) % 3]];
      if ((a.x() - x0) * (b.x() - x0) > 0 || a.x() == b.x()) continue;
      ends[n++] = a + (x0 - a.x()) / (b.x() - a.x()) * (b - a);
    }
    if (n < 2) continue;
    const int pieces = 1 + static_cast<int>((ends[1] - ends[0]).norm() / step);
    for (int i = 0; i <= pieces; ++i) out.push_back(ends[0] + (ends[1] - ends[0]) * (double(i) / pieces));
  }
  return out;
}

// The nose tip: along the front silhouette of the midline section, binned
// by height, the bin 0.6-1.3 S below the crown that stands out most in front
// of the silhouette both 0.2 S above and 0.2 S below it (the chin stands out
// only from the neck below it). Prominence, not the frontmost
// point, so a head pitched back (forehead foremost) still finds it. Not
// above 0.6 S: on a flat-nosed CT head (the bangs head in its file's axes)
// a forehead point on the scalp (above 0.46 S) stood out more than the nose
// (0.84 S), and the gate refused a right scalp.
std::optional<Eigen::Vector3d> nose_tip(const TriMesh& head, const HeadLandmarks& l) {
  const double top = l.crown.y(), s = l.cap_breadth_m, bin = 0.02 * s;
  const int bins = 100;  // 0 to 2 S
  std::vector<std::optional<Eigen::Vector3d>> front(bins);
  for (const auto& p : midline_section(head, l.crown.x(), 0.25 * bin)) {
    const int i = static_cast<int>((top - p.y()) / bin);
    if (i >= 0 && i < bins && (!front[i] || p.z() > front[i]->z())) front[i] = p;
  }
  const int reach = 10;  // 0.2 S
  std::optional<Eigen::Vector3d> best;
  double best_prominence = -1e300;
  for (int i = 30; i <= 65 && i + reach < bins; ++i) {
    if (!front[i] || !front[i - reach] || !front[i + reach]) continue;
    const double prominence = front[i]->z() - std::max(front[i - reach]->z(), front[i + reach]->z());
    if (prominence > best_prominence) best_prominence = prominence, best = front[i];
  }
  return best;
}

FaceLandmarks find_face(const TriMesh& head, const HeadLandmarks& l) {
  const double s = l.cap_breadth_m;
  FaceLandmarks out;
  const auto nose = nose_tip(head, l);
  if (!nose) return out;
  out.nose = *nose, out.have_nose = true;
  for (const auto& v : head.vertices) {
    const double above = (v.y() - out.nose.y()) / s;
    for (int side = 0; side < 2; ++side) {
      const double x = l.crown.x() + (side ? -0.2 : 0.2) * s;
      if (above > 0.12 && above < 0.32 && std::abs(v.x() - x) < 0.06 * s &&
          (!out.have_eye[side] || v.z() > out.eye[side].z()))
        out.eye[side] = v, out.have_eye[side] = true;
    }
  }
  return out;
}

Gate gate(std::string measure, double value, double low, double high, std::string unit, std::string cause) {
  Gate g{std::move(measure), value, low, high, std::move(unit), std::move(cause)};
  g.pass = value >= low && value <= high;
  return g;
}

}  // namespace

std::string Gate::message() const {
  std::ostringstream m;
  m << measure << " " << value << (unit.empty() ? "" : " ") << unit;
  if (!std::isfinite(low)) m << " above " << high;
  else if (!std::isfinite(high)) m << " below " << low;
  else m << " outside " << low << "-" << high;
  m << (unit.empty() ? "" : " ") << unit << ": " << cause;
  return m.str();
}

std::vector<Gate> check_plausibility(const PreprocessResult& r, const PlausibilityLimits& lim) {
  const double inf = std::numeric_limits<double>::infinity();
  const TriMesh& scalp = r.remeshed.mesh;
  const double s = r.landmarks.cap_breadth_m;
  std::vector<Gate> gates;
  gates.push_back(gate("scalp area", r.scalp_area_m2 * 1e4, lim.min_area_cm2, lim.max_area_cm2, "cm2",
                       "not a human scalp: wrong --units, a head that is not a head, or the wrong piece"));
  gates.push_back(gate("scalp share of the head", r.scalp_area_m2 / surface_area(r.isolated.mesh), lim.min_share,
                       lim.max_share, "",
                       "the head is cut short (no face or neck), or the hairline found the wrong side; check --up/--front"));
  const FaceLandmarks l = find_face(r.isolated.mesh, r.landmarks);
  const std::string face_cause = "the scalp covers the face: the front is wrong (pass --up and --front) or the hairline is too low";
  gates.push_back(gate("nose tip to scalp", l.have_nose ? distance_to_mesh(scalp, l.nose) * 1e3 : 0.0,
                       lim.min_nose_clearance_m * 1e3, inf, "mm", face_cause));
  for (int side = 0; side < 2; ++side) {
    const std::string name = side ? "right" : "left";
    gates.push_back(gate(name + " eye to scalp", l.have_eye[side] ? distance_to_mesh(scalp, l.eye[side]) * 1e3 : 0.0,
                         lim.min_eye_clearance_m * 1e3, inf, "mm", face_cause));
    const Ear& ear = r.landmarks.ear[side];
    if (ear.finding == Ear::found)  // a head without ears (some scans and CT heads) has no ear gate
      gates.push_back(gate(name + " ear to scalp", distance_to_mesh(scalp, ear.tip) * 1e3,
                           lim.min_ear_clearance_m * 1e3, inf, "mm",
                           "the scalp covers an ear: up is tilted (pass --up and --front) or the hairline is too low"));
  }
  double lowest = inf;
  for (const auto& v : scalp.vertices) lowest = std::min(lowest, v.y());
  // Without ears, their usual height: 0.8 S below the crown.
  const Ear* ear = r.landmarks.ear;
  const double ears_y = ear[0].finding == Ear::found && ear[1].finding == Ear::found
                            ? 0.5 * (ear[0].tip.y() + ear[1].tip.y())
                            : r.landmarks.crown.y() - 0.8 * s;
  gates.push_back(gate("scalp's lowest point below the ears", (ears_y - lowest) / s, -inf, lim.max_drop_below_ears,
                       "S", "the scalp runs down the neck onto a bust, garment or pedestal; pass --exclude-group or a scalp override"));
  // A scalp asked for coarse (the paper's 104 triangles) strays by about its edge.
  const double hausdorff_limit = std::max(lim.max_hausdorff_m, lim.hausdorff_per_edge * r.remeshed.target_edge_m);
  gates.push_back(gate("Hausdorff to the input", r.remeshed.hausdorff_m * 1e3, 0, hausdorff_limit * 1e3, "mm",
                       "the remeshed scalp strays from the input: a coarser input than --edge-mm, try a smaller --edge-mm"));
  return gates;
}

}  // namespace hairlod
