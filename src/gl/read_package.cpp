#include "gl/read_package.h"

#include <algorithm>

#include "core/error.h"
#include "gl/package_format.h"
#include "gl/read_glb.h"

namespace hairlod {
namespace {

const GlAttribute* attribute(const GlPrimitive& p, const char* name) {
  const auto it = std::find_if(p.attributes.begin(), p.attributes.end(), [&](const GlAttribute& a) { return a.name == name; });
  return it == p.attributes.end() ? nullptr : &*it;
}

// Column `a` of vertex v, its first three floats.
Eigen::Vector3d vec3(const GlPrimitive& p, const GlAttribute& a, size_t v) {
  const float* x = &p.vertices[v * (p.stride / sizeof(float)) + a.offset / sizeof(float)];
  return {x[0], x[1], x[2]};
}

TriMesh triangle_mesh(const GlPrimitive& p, const std::filesystem::path& glb) {
  const GlAttribute* pos = attribute(p, "POSITION");
  if (!pos || p.mode != GlMode::triangles || p.indices.empty() || p.indices.size() % 3)
    fail(glb, "the " + p.name + " primitive has no POSITION triangles");
  TriMesh m;
  for (size_t v = 0; v < p.vertex_count(); ++v) m.vertices.push_back(vec3(p, *pos, v));
  for (size_t i = 0; i < p.indices.size(); i += 3)
    m.faces.emplace_back(int(p.indices[i]), int(p.indices[i + 1]), int(p.indices[i + 2]));
  return m;
}

}  // namespace

Package read_package(const std::filesystem::path& dir) {
  const std::filesystem::path glb = dir / package_format::kGlbFile;
  if (!std::filesystem::exists(glb)) fail(dir, "not a package: no head.glb (make one with scalp_tools preprocess)");
  Package pkg;
  bool head = false, scalp = false, roots = false;
  for (const GlPrimitive& p : read_glb(glb)) {
    if (p.name == package_format::kHead) pkg.head = triangle_mesh(p, glb), head = true;
    if (p.name == package_format::kScalp) pkg.scalp = triangle_mesh(p, glb), scalp = true;
    if (p.name == package_format::kRoots) {
      const GlAttribute *pos = attribute(p, package_format::kPosition), *normal = attribute(p, package_format::kNormal),
                      *face = attribute(p, package_format::kFace);
      if (!pos || !normal || !face || p.mode != GlMode::points) fail(glb, "the roots primitive lacks POSITION, NORMAL or _FACE");
      for (size_t v = 0; v < p.vertex_count(); ++v) {
        pkg.roots.position.push_back(vec3(p, *pos, v));
        pkg.roots.normal.push_back(vec3(p, *normal, v).normalized());
        pkg.roots.face.push_back(int(p.vertices[v * (p.stride / sizeof(float)) + face->offset / sizeof(float)]));
      }
      roots = true;
    }
  }
  if (!head || !scalp || !roots) fail(glb, "not a package: it needs the head, scalp and roots primitives");
  return pkg;
}

}  // namespace hairlod
