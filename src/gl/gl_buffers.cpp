#include "gl/gl_buffers.h"

#include "geometry/vertex_normals.h"

#include <Eigen/Geometry>
#include <cassert>
#include <stdexcept>

namespace hairlod {

PrimitiveBuilder::PrimitiveBuilder(std::string name, GlMode mode) {
  p_.name = std::move(name);
  p_.mode = mode;
}

PrimitiveBuilder& PrimitiveBuilder::attribute(const std::string& name, int components) {
  p_.attributes.push_back({name, components, floats_per_vertex_ * sizeof(float)});
  floats_per_vertex_ += components;
  p_.stride = floats_per_vertex_ * sizeof(float);
  return *this;
}

void PrimitiveBuilder::vertex(std::initializer_list<float> values) {
  assert(values.size() == floats_per_vertex_);
  p_.vertices.insert(p_.vertices.end(), values.begin(), values.end());
}

GlPrimitive PrimitiveBuilder::finish(std::vector<uint32_t> indices) {
  p_.indices = std::move(indices);
  return std::move(p_);
}

GlPrimitive triangle_mesh_primitive(const std::string& name, const TriMesh& mesh) {
  const std::vector<Eigen::Vector3d> n = vertex_normals(mesh);
  PrimitiveBuilder b(name, GlMode::triangles);
  b.attribute("POSITION", 3).attribute("NORMAL", 3);
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Eigen::Vector3d& p = mesh.vertices[v];
    const Eigen::Vector3d u = n[v].norm() > 0 ? n[v] : Eigen::Vector3d::UnitY();
    b.vertex({float(p.x()), float(p.y()), float(p.z()), float(u.x()), float(u.y()), float(u.z())});
  }
  std::vector<uint32_t> idx;
  idx.reserve(mesh.faces.size() * 3);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) idx.push_back(static_cast<uint32_t>(f[k]));
  return b.finish(std::move(idx));
}

}  // namespace hairlod
