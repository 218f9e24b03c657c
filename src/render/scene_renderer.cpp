#include "render/scene_renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <numbers>

#include "core/error.h"
#include "gl/package_format.h"

namespace hairlod {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 tangent;
layout(location = 3) in vec2 uv;
uniform mat4 view_from_world;
uniform mat4 clip_from_view;
uniform float lift;
uniform float point_size;
out vec3 p_view;
out vec3 n_view;
out vec4 t_view;
out vec2 uv_frag;
void main() {
  vec4 p = view_from_world * vec4(position + lift * normal, 1.0);
  p_view = p.xyz;
  n_view = mat3(view_from_world) * normal;  // rigid: no inverse transpose needed
  t_view = vec4(mat3(view_from_world) * tangent.xyz, tangent.w);
  uv_frag = uv;
  gl_Position = clip_from_view * p;
  gl_PointSize = point_size;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 p_view;
in vec3 n_view;
in vec4 t_view;
in vec2 uv_frag;
uniform int mode;  // 0 lit triangles, 1 strand lines, 2 textured hair surfaces
uniform bool kajiya_kay;
uniform vec4 colour;
uniform sampler2D base_colour_texture;
uniform sampler2D normal_texture;
out vec4 fragment;
const vec3 L = vec3(0.28734789, 0.57469577, 0.76626103);  // towards the light: above the camera
const vec3 highlight = vec3(1.0, 0.95, 0.85);
// Strongest where the strand is perpendicular to the half vector, on the
// cone of mirror directions around the strand (Kajiya and Kay 1989, in the
// half-vector form).
float kajiya_kay_specular(vec3 T, vec3 V) {
  float th = dot(T, normalize(L + V));
  return pow(sqrt(max(0.0, 1.0 - th * th)), 80.0);
}
void main() {
  vec3 V = normalize(-p_view);
  if (mode == 1) {
    vec3 T = normalize(n_view);
    float tl = dot(T, L);
    vec3 c = colour.rgb * (0.3 + 0.7 * sqrt(max(0.0, 1.0 - tl * tl)));
    if (kajiya_kay) c += 0.4 * highlight * kajiya_kay_specular(T, V);
    fragment = vec4(c, 1.0);
  } else if (mode == 2) {
    vec4 base = texture(base_colour_texture, uv_frag) * colour;
    if (base.a < 0.02) discard;
    vec3 N = normalize(gl_FrontFacing ? n_view : -n_view);
    vec3 T = normalize(t_view.xyz - N * dot(N, t_view.xyz));
    vec3 B = t_view.w * cross(N, T);  // along the hair
    vec3 m = texture(normal_texture, uv_frag).xyz * 2.0 - 1.0;
    vec3 Nb = normalize(m.x * T + m.y * B + m.z * N);
    vec3 c = base.rgb * (0.3 + 0.7 * max(dot(Nb, L), 0.0));
    if (kajiya_kay) c += 0.3 * highlight * kajiya_kay_specular(normalize(B), V) * base.a;
    fragment = vec4(c, base.a);
  } else {
    vec3 n = normalize(n_view);
    fragment = vec4(colour.rgb * (0.35 + 0.65 * abs(dot(n, L))), 1.0);
  }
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

int location_of(const std::string& semantic) {
  if (semantic == "POSITION") return 0;
  if (semantic == "NORMAL") return 1;
  if (semantic == "TANGENT") return 2;
  if (semantic == "TEXCOORD_0") return 3;
  return -1;
}

bool has(const GlPrimitive& p, const char* semantic) {
  for (const GlAttribute& a : p.attributes)
    if (a.name == semantic) return true;
  return false;
}

}  // namespace

Eigen::Matrix4f view_from_world(const Camera& c) {
  const Eigen::Vector3f f = (c.target - c.eye).normalized(), s = f.cross(c.up).normalized(), u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(c.eye), m(1, 3) = -u.dot(c.eye), m(2, 3) = f.dot(c.eye);
  return m;
}

Eigen::Matrix4f clip_from_view(const Camera& c, float aspect) {
  const float t = 1.f / std::tan(c.fov_y_deg * float(std::numbers::pi) / 360.f);
  const float n = c.near_m, f = c.far_m;
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect, m(1, 1) = t, m(2, 2) = (f + n) / (n - f), m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

unsigned link_program(const char* vertex_source, const char* fragment_source) {
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source), fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw Error("render: shader program does not link");
  return program;
}

RgbaImage read_pixels(int width, int height) {
  std::vector<uint8_t> raw(size_t(width) * size_t(height) * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  RgbaImage img;
  img.width = width, img.height = height;
  img.pixels.resize(raw.size());
  const size_t row = size_t(width) * 4;
  for (int y = 0; y < height; ++y)  // GL's first row is the bottom one
    std::copy_n(raw.begin() + long(size_t(y) * row), row, img.pixels.begin() + long(size_t(height - 1 - y) * row));
  return img;
}

SceneRenderer::SceneRenderer() {
  program_ = link_program(kVertexShader, kFragmentShader);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(2, buffers_);
}

SceneRenderer::~SceneRenderer() {
  for (const Texture& t : textures_) glDeleteTextures(1, &t.id);
  glDeleteBuffers(2, buffers_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

unsigned SceneRenderer::texture_for(const RgbaImage& img) {
  for (const Texture& t : textures_)
    if (t.image.width == img.width && t.image.height == img.height &&
        std::memcmp(t.image.pixels.data(), img.pixels.data(), img.pixels.size()) == 0)
      return t.id;
  GLuint id;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);  // far hair averages its strands instead of aliasing
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  textures_.push_back({img, id});
  return id;
}

void SceneRenderer::draw(const std::vector<GlPrimitive>& prims, const Camera& camera, int width, int height,
                         const ShadingOptions& options) {
  std::vector<const GlPrimitive*> pointers;
  for (const GlPrimitive& p : prims) pointers.push_back(&p);
  draw(pointers, camera, width, height, options);
}

void SceneRenderer::draw(const std::vector<const GlPrimitive*>& prims, const Camera& camera, int width, int height,
                         const ShadingOptions& options) {
  glUseProgram(program_);
  glBindVertexArray(vao_);
  const Eigen::Matrix4f view = view_from_world(camera), proj = clip_from_view(camera, float(width) / float(height));
  glUniformMatrix4fv(glGetUniformLocation(program_, "view_from_world"), 1, GL_FALSE, view.data());
  glUniformMatrix4fv(glGetUniformLocation(program_, "clip_from_view"), 1, GL_FALSE, proj.data());
  glUniform1i(glGetUniformLocation(program_, "kajiya_kay"), options.kajiya_kay ? 1 : 0);
  glUniform1f(glGetUniformLocation(program_, "point_size"), options.point_size);
  glUniform1i(glGetUniformLocation(program_, "base_colour_texture"), 0);
  glUniform1i(glGetUniformLocation(program_, "normal_texture"), 1);
  glViewport(0, 0, width, height);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  for (const GlPrimitive* primitive : prims) {
    const GlPrimitive& p = *primitive;
    if (p.vertices.empty()) continue;
    glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(p.vertices.size() * sizeof(float)), p.vertices.data(), GL_STREAM_DRAW);
    for (int l = 0; l < 4; ++l) glDisableVertexAttribArray(GLuint(l));
    glVertexAttrib3f(1, 0, 0, 1);  // a primitive without normals faces the camera
    glVertexAttrib4f(2, 1, 0, 0, 1);
    glVertexAttrib2f(3, 0, 0);
    for (const GlAttribute& att : p.attributes) {
      const int location = location_of(att.name);
      if (location < 0) continue;
      glEnableVertexAttribArray(GLuint(location));
      glVertexAttribPointer(GLuint(location), att.components, GL_FLOAT, GL_FALSE, GLsizei(p.stride),
                            reinterpret_cast<const void*>(att.offset));
    }
    const bool textured = p.mode == GlMode::triangles && p.base_colour_texture && p.normal_texture &&
                          has(p, "TEXCOORD_0") && has(p, "TANGENT");
    const int mode = textured ? 2 : (p.mode == GlMode::lines || p.mode == GlMode::line_strip) ? 1 : 0;
    glUniform1i(glGetUniformLocation(program_, "mode"), mode);
    glUniform4fv(glGetUniformLocation(program_, "colour"), 1, p.colour);
    glUniform1f(glGetUniformLocation(program_, "lift"), p.mode == GlMode::points ? 0.0005f : 0.f);
    if (textured) {
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, texture_for(*p.base_colour_texture));
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D, texture_for(*p.normal_texture));
      glActiveTexture(GL_TEXTURE0);
      glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    }
    if (p.name == package_format::kScalp) {  // coincident with the head: drawn in front of it
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(-1.f, -4.f);
    }
    if (!p.indices.empty()) {
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(p.indices.size() * sizeof(uint32_t)), p.indices.data(),
                   GL_STREAM_DRAW);
      glDrawElements(static_cast<GLenum>(p.mode), GLsizei(p.indices.size()), GL_UNSIGNED_INT, nullptr);
    } else {
      glDrawArrays(static_cast<GLenum>(p.mode), 0, GLsizei(p.vertex_count()));
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  }
}

}  // namespace hairlod
