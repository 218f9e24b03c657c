#include "geometry/head_landmarks.h"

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
  return h;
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
