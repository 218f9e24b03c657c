#pragma once
// Offscreen pictures of GL primitives (as exported), drawn by SceneRenderer
// (scene_renderer.h: lit triangles, textured and bump-mapped hair surfaces,
// strand lines with an optional Kajiya-Kay highlight) into a 4x multisampled
// framebuffer. Without an explicit camera the view frames the scalp (or,
// without one, all triangles) from the chosen side.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl_buffers.h"
#include "io/write_png.h"
#include "render/scene_renderer.h"

namespace hairlod {

enum class View { front, back, side, top };
bool parse_view(const std::string& name, View& view);  // "front", "back", "side", "top"

struct RenderRequest {
  View view = View::front;
  double azimuth_deg = 0;  // extra turn about +Y (orbit frames)
  std::optional<Camera> camera;  // overrides view and azimuth
  int width = 800, height = 800;
  float point_size = 2;
  bool kajiya_kay = false;
};

// The camera render_scene uses for a side and azimuth: 30 degrees of view
// framing the scalp's head (or every triangle).
Camera framing_camera(const std::vector<GlPrimitive>& primitives, View side, double azimuth_deg = 0);
Camera framing_camera(const std::vector<const GlPrimitive*>& primitives, View side, double azimuth_deg = 0);

// Keeps its shaders and textures between pictures. Needs a current
// OffscreenGl context. render throws Error for a bad size.
class OffscreenRenderer {
 public:
  OffscreenRenderer();
  ~OffscreenRenderer();
  RgbaImage render(const std::vector<GlPrimitive>& primitives, const RenderRequest& request);
  // The same without copying the primitives together.
  RgbaImage render(const std::vector<const GlPrimitive*>& primitives, const RenderRequest& request);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One picture (an OffscreenRenderer made for it).
RgbaImage render_scene(const std::vector<GlPrimitive>& primitives, const RenderRequest& request);

}  // namespace hairlod
