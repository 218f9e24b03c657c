#include "geometry/collapse_short_border_edges.h"

#include <Eigen/Geometry>
#include <map>
#include <set>

#include "geometry/mesh_topology.h"

namespace hairlod {
namespace {

// One pass: collapses the eligible edges, shortest first, skipping any whose
// neighbourhood an earlier collapse of the pass changed. Returns the count.
long long collapse_pass(TriMesh& m, double min_length) {
  std::map<std::pair<int, int>, int> directed;  // (a, b) -> face
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f)
    for (int k = 0; k < 3; ++k) directed[{m.faces[f][k], m.faces[f][(k + 1) % 3]}] = f;
  std::vector<std::set<int>> neighbours(m.vertices.size());
  std::vector<std::vector<int>> faces_of(m.vertices.size());
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f)
    for (int k = 0; k < 3; ++k) faces_of[m.faces[f][k]].push_back(f);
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
  std::vector<char> touched(m.vertices.size(), 0);
  std::vector<char> dead(m.faces.size(), 0);
  long long done = 0;
  for (const auto& [len, ab] : candidates) {
    const auto [a, b] = ab;
    if (touched[a] || touched[b]) continue;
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
    for (int f : faces_of[drop]) {
      const auto& t = m.faces[f];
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
    for (int f : faces_of[drop]) {
      auto& t = m.faces[f];
      if (t[0] == keep || t[1] == keep || t[2] == keep) {
        dead[f] = 1;  // the faces on (a, b)
        continue;
      }
      for (int k = 0; k < 3; ++k)
        if (t[k] == drop) t[k] = keep;
    }
    // The 1-rings of a and b changed: nothing near them collapses again this pass.
    for (int v : {a, b})
      for (int n : neighbours[v]) touched[n] = 1;
    touched[a] = touched[b] = 1;
    ++done;
  }
  if (done == 0) return 0;
  std::vector<int> kept;
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f)
    if (!dead[f]) kept.push_back(f);
  m = submesh(m, kept);
  return done;
}

}  // namespace

long long collapse_short_border_edges(TriMesh& mesh, double min_length) {
  long long n = 0;
  for (long long pass = collapse_pass(mesh, min_length); pass > 0; pass = collapse_pass(mesh, min_length)) n += pass;
  return n;
}

}  // namespace hairlod
