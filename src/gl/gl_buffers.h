#pragma once
// The one GL buffer layout: an interleaved vertex buffer described by
// offset/stride/type per attribute, an optional 32-bit index buffer, and the
// primitive mode; what glBufferData and glVertexAttribPointer take as is.
// The glTF writer (write_glb.h) writes exactly this.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/tri_mesh.h"
#include "io/write_png.h"

namespace hairlod {

enum class GlMode : int { points = 0, lines = 1, line_strip = 3, triangles = 4 };  // GL enum values

struct GlAttribute {
  std::string name;     // glTF semantic: POSITION, NORMAL, TANGENT, TEXCOORD_0, or _CUSTOM
  int components = 3;   // 1..4 floats (GL_FLOAT); every attribute is float
  size_t offset = 0;    // bytes from the start of a vertex
};

struct GlPrimitive {
  std::string name;
  GlMode mode = GlMode::triangles;
  std::vector<GlAttribute> attributes;
  size_t stride = 0;               // bytes per vertex
  std::vector<float> vertices;     // vertex_count * stride / 4 floats, interleaved
  std::vector<uint32_t> indices;   // empty: draw vertices in order
  float colour[4] = {0.8f, 0.8f, 0.8f, 1.f};  // base colour for the material
  // Optional textures (clusters and strips): base colour with alpha, and a
  // tangent-space normal map for bump mapping; need TEXCOORD_0 (and TANGENT).
  std::optional<RgbaImage> base_colour_texture, normal_texture;
  size_t vertex_count() const { return stride ? vertices.size() * sizeof(float) / stride : 0; }
};

// Builds a primitive from per-vertex float columns of the given widths.
class PrimitiveBuilder {
 public:
  PrimitiveBuilder(std::string name, GlMode mode);
  PrimitiveBuilder& attribute(const std::string& name, int components);
  // Appends one vertex: all attributes' floats in declaration order.
  void vertex(std::initializer_list<float> values);
  GlPrimitive finish(std::vector<uint32_t> indices = {});

 private:
  GlPrimitive p_;
  size_t floats_per_vertex_ = 0;
};

// Head or scalp: POSITION and NORMAL (area-weighted vertex normals), TRIANGLES.
GlPrimitive triangle_mesh_primitive(const std::string& name, const TriMesh& mesh);

}  // namespace hairlod
