#include "sim/lod/hair_geometry.h"

#include <cmath>

#include "gl/hair_textures.h"
#include "gl/package_format.h"

namespace hairlod {
namespace {

void set_layout(GlPrimitive& p, const std::string& name, GlMode mode, std::initializer_list<std::pair<const char*, int>> attributes) {
  p.name = name, p.mode = mode;
  p.attributes.clear();
  size_t offset = 0;
  for (const auto& [semantic, components] : attributes) {
    p.attributes.push_back({semantic, components, offset});
    offset += size_t(components) * sizeof(float);
  }
  p.stride = offset;
}

TriMesh posed(TriMesh m, const Eigen::Isometry3d& pose) {
  for (auto& v : m.vertices) v = pose * v;
  return m;
}

}  // namespace

std::vector<GlPrimitive> posed_head_primitives(const Package& package, const Eigen::Isometry3d& pose) {
  return {triangle_mesh_primitive(package_format::kHead, posed(package.head, pose)),
          triangle_mesh_primitive(package_format::kScalp, posed(package.scalp, pose))};
}

void write_strand_line_vertices(const Eigen::Vector3f* x, int n, float* v) {
  for (int i = 0; i < n; ++i, v += 6) {
    Eigen::Vector3f t = i + 1 == n ? Eigen::Vector3f(x[i] - x[i - 1]) : Eigen::Vector3f(x[i + 1] - x[i]);
    const float t2 = t.squaredNorm();
    t = t2 > 0 ? Eigen::Vector3f(t / std::sqrt(t2)) : Eigen::Vector3f::UnitY();
    v[0] = x[i].x(), v[1] = x[i].y(), v[2] = x[i].z(), v[3] = t.x(), v[4] = t.y(), v[5] = t.z();
  }
}

void strand_line_indices(size_t strands, int n, std::vector<uint32_t>& indices) {
  indices.resize(strands * size_t(n - 1) * 2);
  uint32_t* out = indices.data();
  for (size_t s = 0; s < strands; ++s)
    for (int i = 0; i + 1 < n; ++i) *out++ = uint32_t(s * size_t(n) + size_t(i)), *out++ = uint32_t(s * size_t(n) + size_t(i) + 1);
}

void write_strand_lines(const std::vector<Eigen::Vector3f>& x, int n, GlPrimitive& p) {
  const bool was_strands = p.mode == GlMode::lines && p.name == "strands";  // else its indices are another's
  set_layout(p, "strands", GlMode::lines, {{"POSITION", 3}, {"NORMAL", 3}});
  const size_t strands = x.size() / size_t(n);
  p.vertices.resize(x.size() * 6);
  // The counts fix the indices: x.size() points in 2 (x.size() - strands) indices.
  if (!was_strands || p.indices.size() != 2 * (x.size() - strands)) strand_line_indices(strands, n, p.indices);
  for (size_t s = 0; s < strands; ++s) write_strand_line_vertices(&x[s * size_t(n)], n, &p.vertices[6 * s * size_t(n)]);
  // The hair textures' colour, so a segment keeps its colour when its level changes.
  const HairTextureParams hair;
  std::copy(hair.colour, hair.colour + 3, p.colour);
  p.colour[3] = 1.f;
  p.base_colour_texture.reset();
  p.normal_texture.reset();
}

GlPrimitive strand_lines_primitive(const std::vector<Eigen::Vector3f>& x, int n) {
  GlPrimitive p;
  write_strand_lines(x, n, p);
  return p;
}

void write_surface(const HairSurface& s, const std::string& name, GlPrimitive& p) {
  set_layout(p, name, GlMode::triangles, {{"POSITION", 3}, {"NORMAL", 3}, {"TANGENT", 4}, {"TEXCOORD_0", 2}});
  p.vertices.resize(s.vertices() * 12);
  for (size_t i = 0; i < s.vertices(); ++i) {
    float* v = &p.vertices[12 * i];
    const Eigen::Vector3f &x = s.position[i], &n = s.normal[i];
    const Eigen::Vector4f& t = s.tangent[i];
    v[0] = x.x(), v[1] = x.y(), v[2] = x.z(), v[3] = n.x(), v[4] = n.y(), v[5] = n.z();
    v[6] = t.x(), v[7] = t.y(), v[8] = t.z(), v[9] = t.w(), v[10] = s.uv[i].x(), v[11] = s.uv[i].y();
  }
  p.indices.assign(s.triangles.begin(), s.triangles.end());
  static const HairTextures textures = make_hair_textures();
  std::fill(p.colour, p.colour + 4, 1.f);  // the texture carries the colour
  if (!p.base_colour_texture) p.base_colour_texture = textures.base_colour;
  if (!p.normal_texture) p.normal_texture = textures.normal;
}

GlPrimitive surface_primitive(const HairSurface& s, const std::string& name) {
  GlPrimitive p;
  write_surface(s, name, p);
  return p;
}

}  // namespace hairlod
