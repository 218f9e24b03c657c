#include "geometry/collapse_short_border_edges.h"

#include <Eigen/Geometry>
#include <map>
#include <set>

#include "geometry/mesh_topology.h"

namespace hairlod {
namespace {

// One collapse of the shortest eligible border edge; false when none is left.
bool collapse_one(TriMesh& m, double min_length) {
  std::map<std::pair<int, int>, int> directed;  // (a, b) -> face
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f)
    for (int k = 0; k < 3; ++k) directed[{m.faces[f][k], m.faces[f][(k + 1) % 3]}] = f;
  std::vector<std::set<int>> neighbours(m.vertices.size());
  for (const auto& [e, f] : directed) neighbours[e.first].insert(e.second), neighbours[e.second].insert(e.first);
  std::map<int, int> border_next, border_prev;
  for (const auto& [e, f] : directed)
    if (!directed.count({e.second, e.first})) border_next[e.first] = e.second, border_prev[e.second] = e.first;

  std::vector<char> on_border(m.vertices.size(), 0);
  for (const auto& [a, b] : border_next) on_border[a] = on_border[b] = 1;
  // Border edges, and interior edges from a border vertex to an interior one.
  std::vector<std::pair<double, std::pair<int, int>>> candidates;
  for (const auto& [e, f] : directed) {
    const auto [a, b] = e;
    const bool border_edge = border_next.count(a) && border_next.at(a) == b;
    const bool spoke = a < b && on_border[a] != on_border[b];
    const double len = (m.vertices[a] - m.vertices[b]).norm();
    if ((border_edge || spoke) && len < min_length) candidates.push_back({len, {a, b}});
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [len, ab] : candidates) {
    const auto [a, b] = ab;
    const bool border_edge = on_border[a] && on_border[b];
    std::vector<int> common;
    std::set_intersection(neighbours[a].begin(), neighbours[a].end(), neighbours[b].begin(), neighbours[b].end(),
                          std::back_inserter(common));
    if (common.size() != (border_edge ? 1u : 2u)) continue;  // link condition
    int keep, drop;
    if (border_edge) {
      // Keep the endpoint that evens out the two border edges that remain.
      const int pa = border_prev[a], nb = border_next[b];
      const double keep_a = std::max((m.vertices[pa] - m.vertices[a]).norm(), (m.vertices[nb] - m.vertices[a]).norm());
      const double keep_b = std::max((m.vertices[pa] - m.vertices[b]).norm(), (m.vertices[nb] - m.vertices[b]).norm());
      keep = keep_a <= keep_b ? a : b;
    } else {
      keep = on_border[a] ? a : b;  // the interior vertex moves onto the border one: the border is unchanged
    }
    drop = keep == a ? b : a;
    // No face around `drop` may turn over when it moves onto `keep`.
    bool ok = true;
    for (const auto& t : m.faces) {
      int at = -1;
      for (int k = 0; k < 3; ++k) at = t[k] == drop ? k : at;
      if (at < 0 || t[0] == keep || t[1] == keep || t[2] == keep) continue;
      Eigen::Vector3d p[3] = {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
      const Eigen::Vector3d before = (p[1] - p[0]).cross(p[2] - p[0]);
      p[at] = m.vertices[keep];
      const Eigen::Vector3d after = (p[1] - p[0]).cross(p[2] - p[0]);
      if (after.dot(before) <= 0.2 * before.norm() * after.norm()) ok = false;
    }
    if (!ok) continue;
    std::vector<int> kept;
    for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
      auto& t = m.faces[f];
      const bool has_a = t[0] == a || t[1] == a || t[2] == a, has_b = t[0] == b || t[1] == b || t[2] == b;
      if (has_a && has_b) continue;  // the faces on (a, b)
      for (int k = 0; k < 3; ++k)
        if (t[k] == drop) t[k] = keep;
      kept.push_back(f);
    }
    m = submesh(m, kept);
    return true;
  }
  return false;
}

}  // namespace

long long collapse_short_border_edges(TriMesh& mesh, double min_length) {
  long long n = 0;
  while (collapse_one(mesh, min_length)) ++n;
  return n;
}

}  // namespace hairlod
