#pragma once
// Draw GL primitives (as exported: POSITION, NORMAL) with GLSL 330 shaders
// into an offscreen framebuffer: triangles Lambert-lit by a light at the
// camera plus ambient, each in its material colour (the scalp drawn over the
// coincident head with a polygon offset), points as 2 px dots lifted 0.5 mm
// along their normals. The camera frames the scalp (or, without one, all
// triangles) from the chosen side.
#include <string>
#include <vector>

#include "gl/gl_buffers.h"
#include "io/write_png.h"

namespace hairlod {

enum class View { front, back, side, top };
bool parse_view(const std::string& name, View& view);  // "front", "back", "side", "top"

struct RenderRequest {
  View view = View::front;
  double azimuth_deg = 0;  // extra turn about +Y (orbit frames)
  int width = 800, height = 800;
  float point_size = 2;
};

// Needs a current OffscreenGl context. Throws Error for a bad size.
RgbaImage render_scene(const std::vector<GlPrimitive>& primitives, const RenderRequest& request);

}  // namespace hairlod
