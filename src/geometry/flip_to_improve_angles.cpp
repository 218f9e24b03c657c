#include "geometry/flip_to_improve_angles.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "geometry/mesh_topology.h"
#include "geometry/triangle_quality.h"

namespace hairlod {
namespace {

Eigen::Vector3d normal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return (b - a).cross(c - a).normalized();
}

}  // namespace

long long flip_to_improve_angles(TriMesh& mesh, const FlipParams& params) {
  auto& V = mesh.vertices;
  auto& F = mesh.faces;
  const double cos_turn = std::cos(params.max_normal_turn_deg * std::numbers::pi / 180);
  long long flips = 0;
  for (int pass = 0; pass < params.max_passes; ++pass) {
    // Undirected edge -> the faces on it.
    std::unordered_map<unsigned long long, std::vector<int>> faces_of;
    for (int f = 0; f < static_cast<int>(F.size()); ++f)
      for (int k = 0; k < 3; ++k) faces_of[undirected_edge_key(F[f][k], F[f][(k + 1) % 3])].push_back(f);
    long long before = flips;
    std::vector<char> touched(F.size(), 0);
    for (int f = 0; f < static_cast<int>(F.size()); ++f) {
      if (touched[f] || min_angle_deg(V[F[f][0]], V[F[f][1]], V[F[f][2]]) >= params.only_below_deg) continue;
      for (int k = 0; k < 3 && !touched[f]; ++k) {
        const int a = F[f][k], b = F[f][(k + 1) % 3], c = F[f][(k + 2) % 3];
        const auto& on_edge = faces_of[undirected_edge_key(a, b)];
        if (on_edge.size() != 2) continue;  // border or non-manifold
        const int g = on_edge[0] == f ? on_edge[1] : on_edge[0];
        if (touched[g]) continue;
        int d = -1;
        for (int j = 0; j < 3; ++j)
          if (F[g][j] != a && F[g][j] != b) d = F[g][j];
        if (d < 0 || faces_of.count(undirected_edge_key(c, d))) continue;
        const double old_min = std::min(min_angle_deg(V[a], V[b], V[c]), min_angle_deg(V[b], V[a], V[d]));
        const double new_min = std::min(min_angle_deg(V[c], V[a], V[d]), min_angle_deg(V[d], V[b], V[c]));
        if (new_min <= old_min + 1e-9) continue;
        // Same side up as before, and no flip across a crease.
        const Eigen::Vector3d n_old = normal(V[a], V[b], V[c]) + normal(V[b], V[a], V[d]);
        const Eigen::Vector3d n1 = normal(V[c], V[a], V[d]), n2 = normal(V[d], V[b], V[c]);
        if (n1.dot(n_old) <= 0 || n2.dot(n_old) <= 0 || n1.dot(n2) < cos_turn) continue;
        F[f] = Eigen::Vector3i(c, a, d);
        F[g] = Eigen::Vector3i(d, b, c);
        touched[f] = touched[g] = 1;
        ++flips;
      }
    }
    if (flips == before) break;
  }
  return flips;
}

}  // namespace hairlod
