#include "geometry/mesh_topology.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "core/error.h"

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

DisjointSets join_faces_by_edges(const TriMesh& mesh) {
  DisjointSets sets(mesh.faces.size());
  std::unordered_map<unsigned long long, int> first_face;
  first_face.reserve(mesh.faces.size() * 2);
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = first_face.try_emplace(undirected_edge_key(mesh.faces[f][k], mesh.faces[f][(k + 1) % 3]), f);
      if (!inserted) sets.join(f, it->second);
    }
  return sets;
}

}  // namespace

std::vector<int> face_components(const TriMesh& mesh) {
  DisjointSets sets = join_faces_by_edges(mesh);
  std::vector<int> id(mesh.faces.size()), root_id(mesh.faces.size(), -1);
  int next = 0;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    int& r = root_id[sets.find(f)];
    if (r < 0) r = next++;
    id[f] = r;
  }
  return id;
}

std::vector<int> top_component_faces(const TriMesh& mesh) {
  int top_face = -1;
  double top = -1e300;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.vertices[mesh.faces[f][k]].y() > top) {
        top = mesh.vertices[mesh.faces[f][k]].y();
        top_face = f;
      }
  std::vector<int> keep;
  if (top_face < 0) return keep;
  const std::vector<int> comp = face_components(mesh);
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
    if (comp[f] == comp[top_face]) keep.push_back(f);
  return keep;
}

std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh) {
  // A border edge is a directed half-edge whose twin is missing.
  std::unordered_map<unsigned long long, int> count;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++count[undirected_edge_key(f[k], f[(k + 1) % 3])];
  std::unordered_map<int, int> next;  // border half-edge a -> b, keyed by a
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      if (count[undirected_edge_key(a, b)] != 1) continue;
      if (!next.emplace(a, b).second) throw Error("boundary passes twice through vertex " + std::to_string(a));
    }
  std::vector<std::vector<int>> loops;
  while (!next.empty()) {
    std::vector<int> loop;
    int v = next.begin()->first;
    while (true) {
      auto it = next.find(v);
      if (it == next.end()) break;
      loop.push_back(v);
      v = it->second;
      next.erase(it);
    }
    if (v != loop.front()) throw Error("boundary does not close into a loop");
    loops.push_back(std::move(loop));
  }
  return loops;
}

TriMesh submesh(const TriMesh& mesh, const std::vector<int>& faces) {
  TriMesh out;
  out.parts = mesh.parts;
  std::vector<int> index(mesh.vertices.size(), -1);
  for (int f : faces) {
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      int& i = index[mesh.faces[f][k]];
      if (i < 0) {
        i = static_cast<int>(out.vertices.size());
        out.vertices.push_back(mesh.vertices[mesh.faces[f][k]]);
      }
      t[k] = i;
    }
    out.faces.push_back(t);
    if (!mesh.corner_uv.empty())
      for (int k = 0; k < 3; ++k) out.corner_uv.push_back(mesh.corner_uv[3 * f + k]);
    if (!mesh.face_part.empty()) out.face_part.push_back(mesh.face_part[f]);
  }
  return out;
}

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
      auto [it, inserted] = edges.try_emplace(undirected_edge_key(a, b), 0, f);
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
