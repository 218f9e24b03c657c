#include "geometry/cut_level_set.h"

#include <algorithm>
#include <unordered_map>

namespace hairlod {

TriMesh cut_level_set(const TriMesh& mesh, const std::vector<double>& value, std::vector<int>* source_face) {
  TriMesh out;
  out.parts = mesh.parts;
  out.vertices = mesh.vertices;  // compacted at the end
  auto positive = [&](int v) { return value[v] >= -1e-12; };
  std::unordered_map<unsigned long long, int> crossing;
  auto cross = [&](int a, int b) {
    const auto key = (static_cast<unsigned long long>(std::min(a, b)) << 32) | static_cast<unsigned>(std::max(a, b));
    auto [it, inserted] = crossing.try_emplace(key, static_cast<int>(out.vertices.size()));
    if (inserted) {
      const double t = value[a] / (value[a] - value[b]);
      out.vertices.push_back(mesh.vertices[a] + t * (mesh.vertices[b] - mesh.vertices[a]));
    }
    return it->second;
  };
  std::vector<int> kept_from;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    // Walk the triangle's edges in order; the positive part is a polygon of
    // the positive corners and the crossings, in the same cyclic order.
    int poly[4], n = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      if (positive(a)) poly[n++] = a;
      if (positive(a) != positive(b)) poly[n++] = cross(a, b);
    }
    for (int i = 1; i + 1 < n; ++i) {
      out.faces.emplace_back(poly[0], poly[i], poly[i + 1]);
      kept_from.push_back(f);
      if (!mesh.face_part.empty()) out.face_part.push_back(mesh.face_part[f]);
    }
  }
  // Compact: keep only referenced vertices.
  std::vector<int> index(out.vertices.size(), -1);
  std::vector<Eigen::Vector3d> used;
  for (auto& t : out.faces)
    for (int k = 0; k < 3; ++k) {
      int& i = index[t[k]];
      if (i < 0) {
        i = static_cast<int>(used.size());
        used.push_back(out.vertices[t[k]]);
      }
      t[k] = i;
    }
  out.vertices.swap(used);
  if (source_face) *source_face = std::move(kept_from);
  return out;
}

}  // namespace hairlod
