#include "gl/read_package.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "gl/package_format.h"
#include "gl/read_gl_raw.h"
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

// Attribute `name` with at least `components` floats, or null.
const GlAttribute* attribute(const GlPrimitive& p, const char* name, int components) {
  const GlAttribute* a = attribute(p, name);
  return a && a->components >= components ? a : nullptr;
}

TriMesh triangle_mesh(const GlPrimitive& p, const std::filesystem::path& glb) {
  const GlAttribute* pos = attribute(p, package_format::kPosition, 3);
  if (!pos || p.mode != GlMode::triangles || p.indices.empty() || p.indices.size() % 3)
    fail(glb, "the " + p.name + " primitive has no POSITION triangles");
  TriMesh m;
  for (size_t v = 0; v < p.vertex_count(); ++v) m.vertices.push_back(vec3(p, *pos, v));
  for (const auto& x : m.vertices)
    if (!x.allFinite()) fail(glb, "the " + p.name + " primitive has a position that is not finite");
  for (size_t i = 0; i < p.indices.size(); i += 3)
    m.faces.emplace_back(int(p.indices[i]), int(p.indices[i + 1]), int(p.indices[i + 2]));
  return m;
}

}  // namespace

Package read_package(const std::filesystem::path& dir) {
  std::filesystem::path glb = dir / package_format::kGlbFile;
  std::vector<GlPrimitive> primitives;
  if (std::filesystem::exists(glb)) {
    primitives = read_glb(glb);
  } else if (std::filesystem::exists(dir / package_format::kRawLayoutFile)) {
    glb = dir / package_format::kRawLayoutFile;  // a package written with --format gl alone
    primitives = read_gl_raw(glb);
  } else {
    fail(dir, "not a package: no head.glb nor head_layout.json (make one with scalp_tools preprocess)");
  }
  Package pkg;
  bool head = false, scalp = false, roots = false;
  for (const GlPrimitive& p : primitives) {
    if (p.name == package_format::kHead) pkg.head = triangle_mesh(p, glb), head = true;
    if (p.name == package_format::kScalp) pkg.scalp = triangle_mesh(p, glb), scalp = true;
    if (p.name == package_format::kRoots) {
      const GlAttribute *pos = attribute(p, package_format::kPosition, 3),
                        *normal = attribute(p, package_format::kNormal, 3), *face = attribute(p, package_format::kFace, 1);
      if (!pos || !normal || !face || p.mode != GlMode::points) fail(glb, "the roots primitive lacks POSITION, NORMAL or _FACE");
      for (size_t v = 0; v < p.vertex_count(); ++v) {
        pkg.roots.position.push_back(vec3(p, *pos, v));
        pkg.roots.normal.push_back(vec3(p, *normal, v).normalized());
        const float f = p.vertices[v * (p.stride / sizeof(float)) + face->offset / sizeof(float)];
        // Cast only a whole number in int's range (anything else is UB); checked against the scalp below.
        pkg.roots.face.push_back(f >= 0 && f < 2147483520.f && f == std::floor(f) ? int(f) : -1);
      }
      roots = true;
    }
  }
  if (!head || !scalp || !roots) fail(glb, "not a package: it needs the head, scalp and roots primitives");
  for (size_t r = 0; r < pkg.roots.size(); ++r) {
    if (pkg.roots.face[r] < 0 || size_t(pkg.roots.face[r]) >= pkg.scalp.faces.size())
      fail(glb, "root " + std::to_string(r) + "'s _FACE is not one of the scalp's " + std::to_string(pkg.scalp.faces.size()) + " faces");
    if (!pkg.roots.position[r].allFinite() || !pkg.roots.normal[r].allFinite() || pkg.roots.normal[r].squaredNorm() < 0.5)
      fail(glb, "root " + std::to_string(r) + " has a position or normal that is not finite, or a zero normal");
  }
  return pkg;
}

}  // namespace hairlod
