#include "scalp_tools/character_helpers.h"

#include <algorithm>
#include <cmath>

#include "geometry/vertex_normals.h"
#include "synth/synthetic_head.h"

namespace hairlod {
namespace {

// Appends `piece` to `mesh` as a part of its own named `name`.
void add_part(TriMesh& mesh, const TriMesh& piece, const std::string& name) {
  const int base = static_cast<int>(mesh.vertices.size()), part = static_cast<int>(mesh.parts.size());
  if (mesh.face_part.empty()) {
    mesh.parts.push_back({"skin", ""});
    mesh.face_part.assign(mesh.faces.size(), 0);
    mesh.corner_uv.clear();
    return add_part(mesh, piece, name);
  }
  mesh.parts.push_back({name, ""});
  mesh.vertices.insert(mesh.vertices.end(), piece.vertices.begin(), piece.vertices.end());
  for (const auto& f : piece.faces) mesh.faces.push_back(f + Eigen::Vector3i::Constant(base)), mesh.face_part.push_back(part);
}

TriMesh ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& semi_axes) {
  TriMesh m;
  geodesic_sphere(2, m.vertices, m.faces);
  for (auto& v : m.vertices) v = centre + v.normalized().cwiseProduct(semi_axes);
  return m;
}

TriMesh box(const Eigen::Vector3d& centre, double side) {
  TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(centre + side * (Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1) - Eigen::Vector3d::Constant(0.5)));
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A flat rectangle split into n x n quads, corner at `origin`, spanned by u and v.
TriMesh sheet(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v, int n) {
  TriMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.push_back(origin + u * (double(i) / n) + v * (double(j) / n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j;
      m.faces.emplace_back(a, a + n + 1, a + 1);
      m.faces.emplace_back(a + 1, a + n + 1, a + n + 2);
    }
  return m;
}

// The skull above 0.5 S below the crown, pushed 1 cm out along the normals: an open cap.
TriMesh shell(const TriMesh& head, const HeadLandmarks& l) {
  const auto normals = vertex_normals(head);
  TriMesh cap;
  std::vector<int> index(head.vertices.size(), -1);
  for (const auto& f : head.faces) {
    bool keep = true;
    for (int k = 0; k < 3; ++k) keep &= head.vertices[f[k]].y() > l.crown.y() - 0.5 * l.cap_breadth_m;
    if (!keep) continue;
    Eigen::Vector3i g;
    for (int k = 0; k < 3; ++k) {
      if (index[f[k]] < 0) {
        index[f[k]] = static_cast<int>(cap.vertices.size());
        cap.vertices.push_back(head.vertices[f[k]] + 0.01 * normals[f[k]]);
      }
      g[k] = index[f[k]];
    }
    cap.faces.push_back(g);
  }
  return cap;
}

}  // namespace

TriMesh add_character_helpers(const TriMesh& head, const HeadLandmarks& l) {
  const double s = l.cap_breadth_m;
  TriMesh m = head;
  m.parts.clear(), m.face_part.clear(), m.corner_uv.clear();
  auto front_at = [&](double x, double y) {
    double z = -1e300;
    for (const auto& v : head.vertices)
      if (std::abs(v.x() - x) < 0.03 * s && std::abs(v.y() - y) < 0.03 * s) z = std::max(z, v.z());
    return z;
  };
  const double eye_y = l.crown.y() - 0.72 * s, mouth_y = l.crown.y() - 1.12 * s;
  for (double side : {-1.0, 1.0}) {
    const double x = l.crown.x() + side * 0.2 * s, z = front_at(x, eye_y);
    add_part(m, ellipsoid({x, eye_y, z - 0.018}, Eigen::Vector3d::Constant(0.012)), side < 0 ? "EyeRight" : "EyeLeft");
    add_part(m, sheet({x - 0.012, eye_y + 0.008, z + 0.004}, {0.024, 0, 0}, {0, 0.002, 0.006}, 4),
             side < 0 ? "LashesRight" : "LashesLeft");
  }
  add_part(m, ellipsoid({l.crown.x(), mouth_y, front_at(l.crown.x(), mouth_y) - 0.045}, {0.02, 0.008, 0.03}), "Tongue");
  add_part(m, shell(head, l), "HairProxy");
  for (double side : {-1.0, 1.0})
    for (double depth : {1.6, 2.0}) add_part(m, box({l.crown.x() + side * 0.5 * s, l.crown.y() - depth * s, l.crown.z()}, 0.02), "Joint");
  add_part(m, sheet({l.crown.x() - 0.2, l.crown.y() - 2.3 * s, l.crown.z() + 0.12}, {0.4, 0, 0}, {0, 0.25, 0}, 8), "Shirt");
  return m;
}


}  // namespace hairlod
