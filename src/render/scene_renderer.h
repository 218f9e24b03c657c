#pragma once
// Draws GL primitives (as exported: POSITION, NORMAL, TANGENT, TEXCOORD_0)
// with GLSL 330 shaders into the bound framebuffer, for the offscreen
// renderer and the live viewer alike. Light from just above the camera.
//   triangles  Lambert plus ambient in the material colour (the scalp drawn
//              over the coincident head with a polygon offset)
//   textured   clusters and strips: base colour texture times the colour,
//              its alpha as coverage (alpha to coverage on a multisampled
//              target), lit through the tangent-space normal map (bump
//              mapping) with the strands' highlight along the hair
//   lines      strands (NORMAL holds the strand's tangent): the paper's one
//              colour, shaded by the cylinder's diffuse term sin(T, L);
//              with kajiya_kay the Kajiya-Kay highlight sin(T, H)^80
//              added (H the half vector of light and eye)
//   points     2 px dots lifted 0.5 mm along their normals
#include <Eigen/Core>
#include <vector>

#include "gl/gl_buffers.h"

namespace hairlod {

struct Camera {
  Eigen::Vector3f eye{0, 0, 1}, target{0, 0, 0}, up{0, 1, 0};
  float fov_y_deg = 30;
  float near_m = 0.01f, far_m = 100;
};
Eigen::Matrix4f view_from_world(const Camera& c);
Eigen::Matrix4f clip_from_view(const Camera& c, float aspect);

// A linked GLSL program from two sources; throws Error with the compiler's log.
unsigned link_program(const char* vertex_source, const char* fragment_source);

// The bound read framebuffer's colour, width x height, top row first.
RgbaImage read_pixels(int width, int height);

struct ShadingOptions {
  bool kajiya_kay = false;  // the strands' specular highlight (lines and textured hair)
  float point_size = 2;
};

// Needs a current OpenGL 3.3 context; owns its program, vertex array and
// textures (uploaded once per distinct image).
class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Clears to white and draws into the bound framebuffer's width x height.
  void draw(const std::vector<const GlPrimitive*>& primitives, const Camera& camera, int width, int height,
            const ShadingOptions& options = {});
  void draw(const std::vector<GlPrimitive>& primitives, const Camera& camera, int width, int height,
            const ShadingOptions& options = {});

 private:
  unsigned texture_for(const RgbaImage& image);
  unsigned program_ = 0, vao_ = 0, buffers_[2] = {0, 0};
  struct Texture {
    RgbaImage image;
    unsigned id;
  };
  std::vector<Texture> textures_;
};

}  // namespace hairlod
