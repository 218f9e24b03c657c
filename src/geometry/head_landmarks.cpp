#include "geometry/head_landmarks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/cross_sections.h"

namespace hairlod {

std::optional<CapSection> cap_section(const TriMesh& mesh, int slices) {
  if (mesh.faces.empty()) return std::nullopt;
  const SectionProfile prof = section_profile(mesh, slices);
  const int i = cap_fixed_point(prof);
  if (i < 1 || prof.step <= 0) return std::nullopt;
  // Refine d* between slices i-1 and i by bisection on the exact section.
  double lo = (i - 1) * prof.step, hi = i * prof.step;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    (section_at(mesh, mid).width() <= 2 * mid ? hi : lo) = mid;
  }
  CapSection cap;
  cap.depth = hi;
  const Section s = section_at(mesh, hi);
  cap.centre = Eigen::Vector3d(0.5 * (s.xmin + s.xmax), prof.top - hi, 0.5 * (s.zmin + s.zmax));
  cap.top_width_ratio = section_at(mesh, 0.1 * hi).width() / (2 * hi);
  return cap;
}

HeadLandmarks head_landmarks(const TriMesh& mesh, const CapSection& cap) {
  HeadLandmarks h;
  h.crown = Eigen::Vector3d(cap.centre.x(), bounds(mesh.vertices).max.y(), cap.centre.z());
  h.cap_breadth_m = 2 * cap.depth;
  find_ears(mesh.vertices, h);
  return h;
}

void find_ears(const std::vector<Eigen::Vector3d>& points, HeadLandmarks& head) {
  const double s = head.cap_breadth_m, pi = 3.14159265358979323846;
  for (int side = 0; side < 2; ++side) {
    const double sign = side ? -1.0 : 1.0;
    double cap_half = 0, low_half = 0, tip_out = -1;
    EarSpan span{pi, 0, 1e300};
    Ear& ear = head.ear[side];
    for (const auto& v : points) {
      const double t = (head.crown.y() - v.y()) / s, out = sign * (v.x() - head.crown.x()) / s;
      if (t >= 0.3 && t < 0.55) cap_half = std::max(cap_half, out);
      if (t >= 0.55 && t <= 1.0) low_half = std::max(low_half, out);
      const double a = std::abs(std::atan2(v.x() - head.crown.x(), v.z() - head.crown.z()));
      if (out <= 0.54 || t < 0.45 || t > 1.1 || a < pi / 4 || a > 3 * pi / 4) continue;
      span.azimuth_min_rad = std::min(span.azimuth_min_rad, a);
      span.azimuth_max_rad = std::max(span.azimuth_max_rad, a);
      span.top_depth = std::min(span.top_depth, t);
      if (t >= 0.55 && t <= 1.0 && out > tip_out) tip_out = out, ear.tip = v;
    }
    if (tip_out > 0) {
      ear.finding = Ear::found;
      ear.span = span;
    } else {
      ear.finding = low_half <= cap_half + 0.01 ? Ear::absent : Ear::unclear;
    }
  }
}

std::string implausible_head(const std::optional<CapSection>& cap) {
  if (!cap) return "no rounded top: every horizontal section is wider than twice its depth (flat or degenerate)";
  std::ostringstream why;
  const double s = 2 * cap->depth;
  if (s < 0.10 || s > 0.25) {
    why << "skull cap breadth " << s << " m is not a human head's (0.10-0.25 m); wrong --units?";
    return why.str();
  }
  // A sphere gives 2 sqrt(0.05 * 0.95) = 0.44, a taller skull less; a flat top gives 1.
  if (cap->top_width_ratio > 0.8) {
    why << "top is flat, not a rounded skull (section width ratio " << cap->top_width_ratio << ")";
    return why.str();
  }
  return "";
}

}  // namespace hairlod
