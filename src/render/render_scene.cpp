#include "render/render_scene.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace hairlod {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_from_world;
uniform mat4 clip_from_view;
uniform float lift;
uniform float point_size;
out vec3 normal_view;
void main() {
  vec4 p = view_from_world * vec4(position + lift * normal, 1.0);
  normal_view = mat3(view_from_world) * normal;
  gl_Position = clip_from_view * p;
  gl_PointSize = point_size;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 normal_view;
uniform vec4 colour;
out vec4 fragment;
void main() {
  vec3 n = normalize(normal_view);
  float lambert = abs(n.z);  // light at the camera, looking down -z
  fragment = vec4(colour.rgb * (0.35 + 0.65 * lambert), 1.0);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(std::string("render: shader does not compile: ") + log);
  }
  return s;
}

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized(), s = f.cross(up).normalized(), u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye), m(1, 3) = -u.dot(eye), m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f perspective(float fovy_rad, float aspect, float near, float far) {
  const float t = 1.f / std::tan(fovy_rad / 2);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect, m(1, 1) = t, m(2, 2) = (far + near) / (near - far), m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

// Centre and radius to frame: the scalp's box (a head on a body stays framed), else every triangle.
void framing(const std::vector<GlPrimitive>& prims, Eigen::Vector3f& centre, float& radius) {
  auto box_of = [](const GlPrimitive& p, Eigen::AlignedBox3f& box) {
    const size_t stride = p.stride / sizeof(float);
    for (size_t v = 0; v < p.vertex_count(); ++v) box.extend(Eigen::Vector3f(&p.vertices[v * stride]));
  };
  Eigen::AlignedBox3f box;
  for (const auto& p : prims)
    if (p.name == "scalp") box_of(p, box);
  if (box.isEmpty()) {
    for (const auto& p : prims)
      if (p.mode == GlMode::triangles) box_of(p, box);
    centre = box.center();
    radius = 0.5f * box.diagonal().norm();
    return;
  }
  // The head is about 1.7 scalp heights tall and the scalp sits on its top.
  centre = box.center() - Eigen::Vector3f(0, 0.35f * box.sizes().y(), 0);
  radius = 0.6f * box.diagonal().norm();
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
    std::vector<uint8_t> raw(static_cast<size_t>(width_) * height_ * 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    RgbaImage img;
    img.width = width_, img.height = height_;
    img.pixels.resize(raw.size());
    const size_t row = static_cast<size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y)  // GL's first row is the bottom one
      std::copy(raw.begin() + y * row, raw.begin() + (y + 1) * row, img.pixels.begin() + (height_ - 1 - y) * row);
    return img;
  }

 private:
  int width_, height_;
  GLuint fbo_[2], colour_[2], depth_;
};

GLuint link_program() {
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  return program;
}

// view_from_world and clip_from_view for the request, framing `prims`.
void camera(const std::vector<GlPrimitive>& prims, const RenderRequest& req, Eigen::Matrix4f& view,
            Eigen::Matrix4f& proj) {
  Eigen::Vector3f centre;
  float radius = 1;
  framing(prims, centre, radius);
  Eigen::Vector3f dir(0, 0, 1), up(0, 1, 0);
  switch (req.view) {
    case View::front: break;
    case View::back: dir = {0, 0, -1}; break;
    case View::side: dir = {1, 0, 0}; break;
    case View::top: dir = {0, 1, 0}, up = {0, 0, -1}; break;
  }
  const float a = static_cast<float>(req.azimuth_deg * std::numbers::pi / 180);
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(a, Eigen::Vector3f::UnitY()).toRotationMatrix();
  const float fov = 30.f * static_cast<float>(std::numbers::pi) / 180.f;
  const float distance = radius / std::sin(fov / 2);
  view = look_at(centre + turn * dir * distance, centre, turn * up);
  proj = perspective(fov, float(req.width) / req.height, distance - 2 * radius, distance + 3 * radius);
}

void draw(const GlPrimitive& p, GLuint program, float point_size) {
  GLuint buffers[2];
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, p.vertices.size() * sizeof(float), p.vertices.data(), GL_STATIC_DRAW);
  glDisableVertexAttribArray(1);
  glVertexAttrib3f(1, 0, 0, 1);  // a primitive without normals faces the camera
  for (const GlAttribute& att : p.attributes) {
    const int location = att.name == "POSITION" ? 0 : att.name == "NORMAL" ? 1 : -1;
    if (location < 0) continue;
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, att.components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(p.stride),
                          reinterpret_cast<const void*>(att.offset));
  }
  glUniform4fv(glGetUniformLocation(program, "colour"), 1, p.colour);
  glUniform1f(glGetUniformLocation(program, "lift"), p.mode == GlMode::points ? 0.0005f : 0.f);
  glUniform1f(glGetUniformLocation(program, "point_size"), point_size);
  if (p.name == "scalp") {  // coincident with the head: drawn in front of it
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.f, -4.f);
  }
  if (!p.indices.empty()) {
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, p.indices.size() * sizeof(uint32_t), p.indices.data(), GL_STATIC_DRAW);
    glDrawElements(static_cast<GLenum>(p.mode), static_cast<GLsizei>(p.indices.size()), GL_UNSIGNED_INT, nullptr);
  } else {
    glDrawArrays(static_cast<GLenum>(p.mode), 0, static_cast<GLsizei>(p.vertex_count()));
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDeleteBuffers(2, buffers);
}

}  // namespace

bool parse_view(const std::string& name, View& view) {
  if (name == "front") view = View::front;
  else if (name == "back") view = View::back;
  else if (name == "side") view = View::side;
  else if (name == "top") view = View::top;
  else return false;
  return true;
}

RgbaImage render_scene(const std::vector<GlPrimitive>& prims, const RenderRequest& req) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (req.width < 16 || req.height < 16 || req.width > max_size || req.height > max_size)
    throw Error("--size " + std::to_string(req.width) + "x" + std::to_string(req.height) + ": each side must be 16 to " +
                std::to_string(max_size) + " pixels");
  const Framebuffer fb(req.width, req.height);
  const GLuint program = link_program();
  glUseProgram(program);
  Eigen::Matrix4f view, proj;
  camera(prims, req, view, proj);
  glUniformMatrix4fv(glGetUniformLocation(program, "view_from_world"), 1, GL_FALSE, view.data());
  glUniformMatrix4fv(glGetUniformLocation(program, "clip_from_view"), 1, GL_FALSE, proj.data());
  glViewport(0, 0, req.width, req.height);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  GLuint vao;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  for (const GlPrimitive& p : prims) draw(p, program, req.point_size);
  RgbaImage img = fb.read();
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(program);
  if (glGetError() != GL_NO_ERROR) throw Error("render: OpenGL reported an error");
  return img;
}

}  // namespace hairlod
