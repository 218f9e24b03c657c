#include "sim/lod/hair_geometry.h"

#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

namespace {

// The unit vector from a to b (3 floats each) into t, +Y where they coincide:
// the arithmetic of write_strand_line_vertices' four-wide path, lane for lane.
void unit_between(const float* a, const float* b, float* t) {
  const float dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  const float d2 = dx * dx + (dy * dy + dz * dz);
  if (d2 > 0) {
    const float d = std::sqrt(d2);
    t[0] = dx / d, t[1] = dy / d, t[2] = dz / d;
  } else {
    t[0] = 0, t[1] = 1, t[2] = 0;
  }
}

}  // namespace

void write_strand_line_vertices(const Eigen::Vector3f* points, int n, float* v) {
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "points are packed floats");
  const float* x = points->data();
  int i = 0;
#if defined(__SSE2__)
  // Four points at a time while each has a next point: their segments lane
  // by lane, one square root and three divisions for four tangents (the
  // scalar arithmetic, so the same floats). A full head's 4.8 million points
  // a frame took 1.5 times as long one at a time (results/scale/README.md).
  for (; i + 4 < n; i += 4) {
    const float* p = x + 3 * i;
    alignas(16) float d[12];
    _mm_store_ps(d, _mm_sub_ps(_mm_loadu_ps(p + 3), _mm_loadu_ps(p)));
    _mm_store_ps(d + 4, _mm_sub_ps(_mm_loadu_ps(p + 7), _mm_loadu_ps(p + 4)));
    _mm_store_ps(d + 8, _mm_sub_ps(_mm_loadu_ps(p + 11), _mm_loadu_ps(p + 8)));
    const __m128 dx = _mm_setr_ps(d[0], d[3], d[6], d[9]), dy = _mm_setr_ps(d[1], d[4], d[7], d[10]),
                 dz = _mm_setr_ps(d[2], d[5], d[8], d[11]);
    const __m128 d2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_add_ps(_mm_mul_ps(dy, dy), _mm_mul_ps(dz, dz)));
    const __m128 len = _mm_sqrt_ps(d2), apart = _mm_cmpgt_ps(d2, _mm_setzero_ps());
    alignas(16) float tx[4], ty[4], tz[4];
    _mm_store_ps(tx, _mm_and_ps(apart, _mm_div_ps(dx, len)));
    _mm_store_ps(ty, _mm_or_ps(_mm_and_ps(apart, _mm_div_ps(dy, len)), _mm_andnot_ps(apart, _mm_set1_ps(1.f))));
    _mm_store_ps(tz, _mm_and_ps(apart, _mm_div_ps(dz, len)));
    for (int k = 0; k < 4; ++k, v += 6)
      v[0] = p[3 * k], v[1] = p[3 * k + 1], v[2] = p[3 * k + 2], v[3] = tx[k], v[4] = ty[k], v[5] = tz[k];
  }
#endif
  for (; i < n; ++i, v += 6) {
    v[0] = x[3 * i], v[1] = x[3 * i + 1], v[2] = x[3 * i + 2];
    if (n == 1) v[3] = 0, v[4] = 1, v[5] = 0;
    else if (i + 1 < n) unit_between(x + 3 * i, x + 3 * i + 3, v + 3);
    else unit_between(x + 3 * i - 3, x + 3 * i, v + 3);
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
