#include "sim/hair_geometry.h"

#include "gl/hair_textures.h"

namespace hairlod {

GlPrimitive strand_lines_primitive(const std::vector<Eigen::Vector3f>& x, int n) {
  PrimitiveBuilder b("strands", GlMode::lines);
  b.attribute("POSITION", 3).attribute("NORMAL", 3);
  std::vector<uint32_t> idx;
  for (size_t i = 0; i < x.size(); ++i) {
    const bool last = (i + 1) % size_t(n) == 0;
    Eigen::Vector3f t = last ? Eigen::Vector3f(x[i] - x[i - 1]) : Eigen::Vector3f(x[i + 1] - x[i]);
    t = t.norm() > 0 ? t.normalized() : Eigen::Vector3f::UnitY();
    b.vertex({x[i].x(), x[i].y(), x[i].z(), t.x(), t.y(), t.z()});
    if (!last) idx.push_back(uint32_t(i)), idx.push_back(uint32_t(i + 1));
  }
  GlPrimitive p = b.finish(std::move(idx));
  // The hair textures' colour, so a segment keeps its colour when its level changes.
  const HairTextureParams hair;
  std::copy(hair.colour, hair.colour + 3, p.colour);
  p.colour[3] = 1.f;
  return p;
}

GlPrimitive surface_primitive(const HairSurface& s, const std::string& name) {
  PrimitiveBuilder b(name, GlMode::triangles);
  b.attribute("POSITION", 3).attribute("NORMAL", 3).attribute("TANGENT", 4).attribute("TEXCOORD_0", 2);
  for (size_t i = 0; i < s.vertices(); ++i) {
    const Eigen::Vector3f &x = s.position[i], &n = s.normal[i];
    const Eigen::Vector4f& t = s.tangent[i];
    b.vertex({x.x(), x.y(), x.z(), n.x(), n.y(), n.z(), t.x(), t.y(), t.z(), t.w(), s.uv[i].x(), s.uv[i].y()});
  }
  GlPrimitive p = b.finish(s.triangles);
  static const HairTextures textures = make_hair_textures();
  std::fill(p.colour, p.colour + 4, 1.f);  // the texture carries the colour
  p.base_colour_texture = textures.base_colour;
  p.normal_texture = textures.normal;
  return p;
}

}  // namespace hairlod
