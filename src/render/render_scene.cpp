#include "render/render_scene.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "gl/package_format.h"
#include "render/scene_renderer.h"

namespace hairlod {
namespace {

// Centre and radius to frame: the scalp's box (a head on a body stays framed), else every triangle.
void framing(const std::vector<const GlPrimitive*>& prims, Eigen::Vector3f& centre, float& radius) {
  auto box_of = [](const GlPrimitive& p, Eigen::AlignedBox3f& box) {
    const size_t stride = p.stride / sizeof(float);
    for (size_t v = 0; v < p.vertex_count(); ++v) box.extend(Eigen::Vector3f(&p.vertices[v * stride]));
  };
  Eigen::AlignedBox3f box;
  for (const GlPrimitive* p : prims)
    if (p->name == package_format::kScalp) box_of(*p, box);
  if (box.isEmpty()) {
    for (const GlPrimitive* p : prims)
      if (p->mode == GlMode::triangles) box_of(*p, box);
    centre = box.center();
    radius = 0.5f * box.diagonal().norm();
    return;
  }
  // The head is about 1.7 scalp heights tall and the scalp sits on its top.
  centre = box.center() - Eigen::Vector3f(0, 0.35f * box.sizes().y(), 0);
  radius = 0.6f * box.diagonal().norm();
}

std::vector<const GlPrimitive*> pointers_to(const std::vector<GlPrimitive>& prims) {
  std::vector<const GlPrimitive*> out;
  for (const GlPrimitive& p : prims) out.push_back(&p);
  return out;
}

// A 4x multisampled framebuffer and a plain one it resolves into for reading.
class Framebuffer {
 public:
  Framebuffer(int width, int height) : width_(width), height_(height) {
    glGenFramebuffers(2, fbo_);
    glGenRenderbuffers(2, colour_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw Error("render: framebuffer incomplete");
    glBindRenderbuffer(GL_RENDERBUFFER, colour_[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_[1]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_[1]);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_[0]);
  }
  ~Framebuffer() {
    glDeleteFramebuffers(2, fbo_);
    glDeleteRenderbuffers(2, colour_);
    glDeleteRenderbuffers(1, &depth_);
  }
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Resolves the samples and reads the image, top row first.
  RgbaImage read() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_[1]);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_[1]);
    return read_pixels(width_, height_);
  }

 private:
  int width_, height_;
  GLuint fbo_[2], colour_[2], depth_;
};

}  // namespace

bool parse_view(const std::string& name, View& view) {
  if (name == "front") view = View::front;
  else if (name == "back") view = View::back;
  else if (name == "side") view = View::side;
  else if (name == "top") view = View::top;
  else return false;
  return true;
}

Camera framing_camera(const std::vector<GlPrimitive>& prims, View side, double azimuth_deg) {
  return framing_camera(pointers_to(prims), side, azimuth_deg);
}

Camera framing_camera(const std::vector<const GlPrimitive*>& prims, View side, double azimuth_deg) {
  Eigen::Vector3f centre;
  float radius = 1;
  framing(prims, centre, radius);
  Eigen::Vector3f dir(0, 0, 1), up(0, 1, 0);
  switch (side) {
    case View::front: break;
    case View::back: dir = {0, 0, -1}; break;
    case View::side: dir = {1, 0, 0}; break;
    case View::top: dir = {0, 1, 0}, up = {0, 0, -1}; break;
  }
  const float a = static_cast<float>(azimuth_deg * std::numbers::pi / 180);
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(a, Eigen::Vector3f::UnitY()).toRotationMatrix();
  Camera c;
  c.fov_y_deg = 30;
  const float distance = radius / std::sin(c.fov_y_deg * float(std::numbers::pi) / 360.f);
  c.eye = centre + turn * dir * distance, c.target = centre, c.up = turn * up;
  c.near_m = distance - 2 * radius, c.far_m = distance + 3 * radius;
  return c;
}

struct OffscreenRenderer::Impl {
  SceneRenderer renderer;
};

OffscreenRenderer::OffscreenRenderer() : impl_(std::make_unique<Impl>()) {}
OffscreenRenderer::~OffscreenRenderer() = default;

RgbaImage OffscreenRenderer::render(const std::vector<GlPrimitive>& prims, const RenderRequest& req) {
  return render(pointers_to(prims), req);
}

RgbaImage OffscreenRenderer::render(const std::vector<const GlPrimitive*>& prims, const RenderRequest& req) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (req.width < 16 || req.height < 16 || req.width > max_size || req.height > max_size)
    throw Error("--size " + std::to_string(req.width) + "x" + std::to_string(req.height) + ": each side must be 16 to " +
                std::to_string(max_size) + " pixels");
  const Camera camera = req.camera ? *req.camera : framing_camera(prims, req.view, req.azimuth_deg);
  const Framebuffer fb(req.width, req.height);
  ShadingOptions shading;
  shading.kajiya_kay = req.kajiya_kay, shading.point_size = req.point_size;
  impl_->renderer.draw(prims, camera, req.width, req.height, shading);
  RgbaImage img = fb.read();
  if (glGetError() != GL_NO_ERROR) throw Error("render: OpenGL reported an error");
  return img;
}

RgbaImage render_scene(const std::vector<GlPrimitive>& prims, const RenderRequest& req) {
  OffscreenRenderer r;
  return r.render(prims, req);
}

}  // namespace hairlod
