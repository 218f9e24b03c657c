#include "sim/lod/hair_view.h"

#include <algorithm>
#include <numbers>

namespace hairlod {

std::optional<Camera> scene_camera(const RenderSpec& r, double t) {
  if (r.camera.empty()) return std::nullopt;
  auto after = std::upper_bound(r.camera.begin(), r.camera.end(), t,
                                [](double time, const CameraKey& k) { return time < k.t_s; });
  const CameraKey& b = after == r.camera.end() ? r.camera.back() : *after;
  const CameraKey& a = after == r.camera.begin() ? r.camera.front() : *(after - 1);
  const double w = b.t_s > a.t_s ? std::clamp((t - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0) : 0.0;
  Camera c;
  c.eye = ((1 - w) * a.eye_m + w * b.eye_m).cast<float>();
  c.target = ((1 - w) * a.target_m + w * b.target_m).cast<float>();
  c.fov_y_deg = float(r.fov_deg);
  const float d = (c.eye - c.target).norm();
  c.near_m = std::max(0.005f, 0.05f * d), c.far_m = d + 10.f;
  return c;
}

std::vector<Eigen::Vector3f> segment_roots(const std::vector<Eigen::Vector3f>& x, size_t masses_per_segment) {
  std::vector<Eigen::Vector3f> roots;
  for (size_t i = 0; i < x.size(); i += masses_per_segment) roots.push_back(x[i]);
  return roots;
}

void choose_levels(const RenderSpec& r, const LevelView& view, const std::vector<Eigen::Vector3f>& roots,
                   std::vector<HairLevel>& levels) {
  levels.resize(roots.size(), HairLevel::strands);
  if (r.level == LevelChoice::by_width) {
    const double fov = view.fov_y_deg * std::numbers::pi / 180;
    for (size_t s = 0; s < roots.size(); ++s)
      levels[s] = level_by_width(
          projected_width_px(view.segment_width_m, (roots[s] - view.eye).norm(), fov, view.viewport_px), levels[s], r.thresholds);
    return;
  }
  if (r.level != LevelChoice::by_distance) {
    const HairLevel fixed = r.level == LevelChoice::strands    ? HairLevel::strands
                            : r.level == LevelChoice::clusters ? HairLevel::clusters
                                                               : HairLevel::strips;
    std::fill(levels.begin(), levels.end(), fixed);
    return;
  }
  for (size_t s = 0; s < roots.size(); ++s)
    levels[s] = level_by_distance((roots[s] - view.eye).norm(), levels[s], r.thresholds);
}

}  // namespace hairlod
