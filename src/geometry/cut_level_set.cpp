#include "geometry/cut_level_set.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "geometry/mesh_topology.h"

namespace hairlod {

TriMesh cut_level_set(const TriMesh& mesh, std::vector<double> value, double snap_fraction) {
  // Snap: a crossing at parameter t < snap_fraction from vertex a moves onto a.
  std::vector<char> snap(value.size(), 0);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      if ((value[a] > 0) == (value[b] > 0) || value[a] == value[b]) continue;
      const double t = value[a] / (value[a] - value[b]);
      if (t < snap_fraction) snap[a] = 1;
      if (t > 1 - snap_fraction) snap[b] = 1;
    }
  for (size_t v = 0; v < value.size(); ++v)
    if (snap[v]) value[v] = 0;

  TriMesh out;
  out.parts = mesh.parts;
  out.vertices = mesh.vertices;  // compacted at the end
  // Zero-valued vertices lie on the cut: kept, and no crossing is made next to them.
  auto positive = [&](int v) { return value[v] >= 0; };
  auto crosses = [&](int a, int b) { return (value[a] > 0 && value[b] < 0) || (value[a] < 0 && value[b] > 0); };
  std::unordered_map<unsigned long long, int> crossing;
  auto cross = [&](int a, int b) {
    auto [it, inserted] = crossing.try_emplace(undirected_edge_key(a, b), static_cast<int>(out.vertices.size()));
    if (inserted) {
      const double t = value[a] / (value[a] - value[b]);
      out.vertices.push_back(mesh.vertices[a] + t * (mesh.vertices[b] - mesh.vertices[a]));
    }
    return it->second;
  };
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    // Walk the triangle's edges in order; the positive part is a polygon of
    // the positive corners and the crossings, in the same cyclic order.
    int poly[4], n = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      if (positive(a)) poly[n++] = a;
      if (crosses(a, b)) poly[n++] = cross(a, b);
    }
    for (int i = 1; i + 1 < n; ++i) {
      out.faces.emplace_back(poly[0], poly[i], poly[i + 1]);
      if (!mesh.face_part.empty()) out.face_part.push_back(mesh.face_part[f]);
    }
  }
  // Keep only the vertices the kept faces use.
  std::vector<int> all(out.faces.size());
  std::iota(all.begin(), all.end(), 0);
  return submesh(out, all);
}

}  // namespace hairlod
