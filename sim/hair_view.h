#pragma once
// The scene's render settings applied to one frame: where its camera is,
// and which level each hair segment is drawn at.
#include <optional>
#include <vector>

#include "render/scene_renderer.h"
#include "sim/lod_select.h"
#include "sim/scene.h"

namespace hairlod {

// The camera at time t from the scene's keys (linear between them), or
// nullopt when the scene has none (the renderer frames the head).
std::optional<Camera> scene_camera(const RenderSpec& render, double t_s);

// One level per segment (segment s's root is roots[s]); by_distance keeps
// hysteresis against `levels`' current values (resized to the roots,
// strands for new ones), a fixed level sets them all.
void choose_levels(const RenderSpec& render, const Eigen::Vector3f& eye, const std::vector<Eigen::Vector3f>& roots,
                   std::vector<HairLevel>& levels);

}  // namespace hairlod
