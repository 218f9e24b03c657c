#include "geometry/mesh_topology.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace hairlod {
namespace {

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace

MeshTopology mesh_topology(const TriMesh& mesh) {
  MeshTopology t;
  t.faces = static_cast<long long>(mesh.faces.size());
  std::vector<char> used(mesh.vertices.size(), 0);
  // Undirected edge (lo, hi) -> incident face count and first face.
  std::unordered_map<unsigned long long, std::pair<int, int>> edges;
  edges.reserve(mesh.faces.size() * 2);
  DisjointSets sets(mesh.faces.size());
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      used[a] = 1;
      const auto key = (static_cast<unsigned long long>(std::min(a, b)) << 32) |
                       static_cast<unsigned>(std::max(a, b));
      auto [it, inserted] = edges.try_emplace(key, 0, f);
      ++it->second.first;
      if (!inserted) sets.join(f, it->second.second);
    }
  }
  t.vertices = std::count(used.begin(), used.end(), 1);
  t.edges = static_cast<long long>(edges.size());
  for (const auto& [key, info] : edges) {
    if (info.first == 1) ++t.border_edges;
    if (info.first > 2) ++t.nonmanifold_edges;
  }
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
    if (sets.find(f) == f) ++t.components;
  return t;
}

}  // namespace hairlod
