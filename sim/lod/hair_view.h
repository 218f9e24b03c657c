#pragma once
// The scene's render settings applied to one frame: where its camera is,
// and which level each hair segment is drawn at.
#include <optional>
#include <vector>

#include "render/scene_renderer.h"
#include "sim/lod/lod_select.h"
#include "sim/scene/scene.h"

namespace hairlod {

// The camera at time t from the scene's keys (linear between them), or
// nullopt when the scene has none (the renderer frames the head).
std::optional<Camera> scene_camera(const RenderSpec& render, double t_s);

// Each segment's root: the first of every `masses_per_segment` positions.
std::vector<Eigen::Vector3f> segment_roots(const std::vector<Eigen::Vector3f>& x, size_t masses_per_segment);

// What the level choice sees of the camera and the hair.
struct LevelView {
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
  double fov_y_deg = 30;
  int viewport_px = 480;         // height
  double segment_width_m = 0.008;  // a cluster's width (by_width)
};

// One level per segment (segment s's root is roots[s]); by_distance and
// by_width keep hysteresis against `levels`' current values (resized to the
// roots, strands for new ones), a fixed level sets them all.
void choose_levels(const RenderSpec& render, const LevelView& view, const std::vector<Eigen::Vector3f>& roots,
                   std::vector<HairLevel>& levels);

}  // namespace hairlod
