#include "scalp_tools/plausibility.h"

#include <limits>
#include <sstream>

#include "geometry/closest_on_triangle.h"
#include "geometry/triangle_quality.h"

namespace hairlod {
namespace {

struct Landmarks {
  Eigen::Vector3d nose, eye[2], ear[2];
  bool have_nose = false, have_eye[2] = {false, false}, have_ear[2] = {false, false};
};

Landmarks find_landmarks(const TriMesh& head, const HeadLandmarks& l) {
  const double top = l.crown.y(), s = l.cap_breadth_m;
  Landmarks out;
  for (const auto& v : head.vertices) {
    const double t = (top - v.y()) / s;
    if (t > 0.5 && t < 1.3 && (!out.have_nose || v.z() > out.nose.z())) out.nose = v, out.have_nose = true;
    for (int side = 0; side < 2; ++side) {
      const double sign = side ? -1.0 : 1.0;
      if (t > 0.55 && t < 1.0 && (!out.have_ear[side] || sign * v.x() > sign * out.ear[side].x()))
        out.ear[side] = v, out.have_ear[side] = true;
    }
  }
  if (!out.have_nose) return out;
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
  m << measure << " " << value << " " << unit << " outside " << low << "-" << high << " " << unit << ": " << cause;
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
  const Landmarks l = find_landmarks(r.isolated.mesh, r.landmarks);
  const std::string face_cause = "the scalp covers the face: the front is wrong (pass --up and --front) or the hairline is too low";
  gates.push_back(gate("nose tip to scalp", l.have_nose ? distance_to_mesh(scalp, l.nose) * 1e3 : 0.0,
                       lim.min_nose_clearance_m * 1e3, inf, "mm", face_cause));
  for (int side = 0; side < 2; ++side) {
    const std::string name = side ? "right" : "left";
    gates.push_back(gate(name + " eye to scalp", l.have_eye[side] ? distance_to_mesh(scalp, l.eye[side]) * 1e3 : 0.0,
                         lim.min_eye_clearance_m * 1e3, inf, "mm", face_cause));
    gates.push_back(gate(name + " ear to scalp", l.have_ear[side] ? distance_to_mesh(scalp, l.ear[side]) * 1e3 : 0.0,
                         lim.min_ear_clearance_m * 1e3, inf, "mm",
                         "the scalp covers an ear: up is tilted (pass --up and --front) or the hairline is too low"));
  }
  double lowest = inf;
  for (const auto& v : scalp.vertices) lowest = std::min(lowest, v.y());
  const double ears_y = 0.5 * (l.ear[0].y() + l.ear[1].y());
  gates.push_back(gate("scalp's lowest point below the ears", (ears_y - lowest) / s, -inf, lim.max_drop_below_ears,
                       "S", "the scalp runs down the neck onto a bust, garment or pedestal; pass --exclude-group or a scalp override"));
  gates.push_back(gate("Hausdorff to the input", r.remeshed.hausdorff_m * 1e3, 0, lim.max_hausdorff_m * 1e3, "mm",
                       "the remeshed scalp strays from the input: a coarser input than --edge-mm, try a smaller --edge-mm"));
  return gates;
}

}  // namespace hairlod
