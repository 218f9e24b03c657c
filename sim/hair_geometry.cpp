#include "sim/hair_geometry.h"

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
  const float brown[4] = {0.35f, 0.2f, 0.1f, 1.f};
  std::copy(brown, brown + 4, p.colour);
  return p;
}

}  // namespace hairlod
