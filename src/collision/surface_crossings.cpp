#include "collision/surface_crossings.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "collision/segment_triangle.h"
#include "geometry/closest_on_triangle.h"
#include "geometry/mesh_topology.h"

namespace hairlod {
namespace {

double longest_edge(const TrianglePlanes& t) {
  return std::max({(t.v[1] - t.v[0]).norm(), (t.v[2] - t.v[1]).norm(), (t.v[0] - t.v[2]).norm()});
}

// Per thread, the query that last tested each face: a fresh stamp per query, and the count only
// rises, so a stamp left by another query (or another surface) never matches this one. True the
// first time face f is offered to the current query.
struct FaceStamps {
  std::vector<long long> seen;
  long long query = 0;
  static FaceStamps& begin_query(size_t faces) {
    thread_local FaceStamps t;
    if (t.seen.size() < faces) t.seen.resize(faces, -1);
    ++t.query;
    return t;
  }
  bool first_time(int f) {
    if (seen[size_t(f)] == query) return false;
    seen[size_t(f)] = query;
    return true;
  }
};

}  // namespace

SurfaceCrossings::SurfaceCrossings(const TriMesh& surface, double cell_m) {
  std::vector<Eigen::AlignedBox3d> boxes;
  Eigen::AlignedBox3d all;
  for (const Eigen::Vector3i& f : surface.faces) {
    const Eigen::Vector3d& a = surface.vertices[size_t(f[0])];
    const Eigen::Vector3d& b = surface.vertices[size_t(f[1])];
    const Eigen::Vector3d& c = surface.vertices[size_t(f[2])];
    planes_.push_back(triangle_planes(a, b, c));
    Eigen::AlignedBox3d box(a);
    box.extend(b), box.extend(c);
    boxes.push_back(box);
    all.extend(box);
  }
  if (cell_m <= 0) {
    double edges = 0;
    for (const TrianglePlanes& t : planes_) edges += (t.v[1] - t.v[0]).norm() + (t.v[2] - t.v[1]).norm() + (t.v[0] - t.v[2]).norm();
    cell_m = planes_.empty() ? 1.0 : std::max(1e-6, edges / double(3 * planes_.size()));  // the mean edge
  }
  grid_ = build_face_grid(boxes, cell_m);
  // The border: edges of one face, and their vertices.
  std::unordered_map<unsigned long long, int> uses;
  for (const Eigen::Vector3i& f : surface.faces)
    for (int k = 0; k < 3; ++k) ++uses[undirected_edge_key(f[k], f[(k + 1) % 3])];
  const auto on_border = [&](const Eigen::Vector3i& f, int k) { return uses[undirected_edge_key(f[k], f[(k + 1) % 3])] == 1; };
  std::vector<char> border_vertex(surface.vertices.size(), 0);
  for (const Eigen::Vector3i& f : surface.faces)
    for (int k = 0; k < 3; ++k)
      if (on_border(f, k)) border_vertex[size_t(f[k])] = border_vertex[size_t(f[(k + 1) % 3])] = 1;
  for (const Eigen::Vector3i& f : surface.faces) {
    unsigned char bits = 0;
    for (int k = 0; k < 3; ++k) {
      if (on_border(f, k)) bits |= 1u << (kEdge + k);
      if (border_vertex[size_t(f[k])]) bits |= 1u << k;
    }
    border_.push_back(bits);
    if (bits) border_edge_m_ = std::max(border_edge_m_, longest_edge(planes_[border_.size() - 1]));
  }
  if (!boxes.empty()) reach_m_ = 2 * all.sizes().norm();
}

int SurfaceCrossings::crossings(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const {
  if (planes_.empty()) return 0;
  // The segment in cell units, clipped to the grid's box.
  const Eigen::Vector3d a = (p - grid_.origin) * grid_.inv_cell, d = (q - p) * grid_.inv_cell;
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (a[k] < 0 || a[k] >= grid_.dims[k]) return 0;
      continue;
    }
    double lo = (0 - a[k]) / d[k], hi = (grid_.dims[k] - a[k]) / d[k];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo), t1 = std::min(t1, hi);
  }
  if (t0 > t1) return 0;
  FaceStamps& stamps = FaceStamps::begin_query(planes_.size());
  std::vector<double> hits;
  const Eigen::Vector3d start = a + t0 * d;
  Eigen::Vector3i cell, step;
  Eigen::Vector3d next, delta;
  for (int k = 0; k < 3; ++k) {
    cell[k] = std::clamp(int(std::floor(start[k])), 0, grid_.dims[k] - 1);
    step[k] = d[k] > 0 ? 1 : -1;
    delta[k] = d[k] != 0 ? std::abs(1 / d[k]) : INFINITY;
    const double boundary = d[k] > 0 ? cell[k] + 1 : cell[k];
    next[k] = d[k] != 0 ? (boundary - a[k]) / d[k] : INFINITY;
  }
  for (;;) {
    const int c = grid_.cell(cell.x(), cell.y(), cell.z());
    for (int i = grid_.first[size_t(c)]; i < grid_.first[size_t(c) + 1]; ++i) {
      const int f = grid_.faces[size_t(i)];
      if (!stamps.first_time(f)) continue;
      const double t = segment_triangle_contact(p, q, planes_[size_t(f)]);
      if (t >= 0) hits.push_back(t);
    }
    const int k = next.x() < next.y() ? (next.x() < next.z() ? 0 : 2) : (next.y() < next.z() ? 1 : 2);
    if (next[k] > t1) break;
    cell[k] += step[k];
    if (cell[k] < 0 || cell[k] >= grid_.dims[k]) break;
    next[k] += delta[k];
  }
  std::sort(hits.begin(), hits.end());
  // Two faces met within 1e-9 of the segment's length (a nanometre on a head): through their shared edge or vertex.
  for (size_t i = 1; i < hits.size(); ++i)
    if (hits[i] - hits[i - 1] <= 1e-9) return -1;
  return int(hits.size());
}

bool SurfaceCrossings::beside_border(const Eigen::Vector3d& p) const {
  if (planes_.empty() || border_edge_m_ == 0) return false;
  FaceStamps& stamps = FaceStamps::begin_query(planes_.size());
  double best = INFINITY;
  int best_feature = kFace, best_face = -1;
  // Boxes of growing half-width r around p: every face within r of p has its box in the box's cells,
  // so once the nearest face found is within r it is the nearest. Once r reaches the longest edge of
  // a border face, a nearest face farther than r cannot have p within its longest edge: not beside
  // (the answer without that bound, at a fraction of the cost for a mass deep inside).
  for (double r = 1 / grid_.inv_cell;; r *= 2) {
    Eigen::Vector3i lo, hi;
    if (grid_.cells_of(p.array() - r, p.array() + r, lo, hi))
      for (int k = lo.z(); k <= hi.z(); ++k)
        for (int j = lo.y(); j <= hi.y(); ++j)
          for (int i = lo.x(); i <= hi.x(); ++i) {
            const int c = grid_.cell(i, j, k);
            for (int e = grid_.first[size_t(c)]; e < grid_.first[size_t(c) + 1]; ++e) {
              const int f = grid_.faces[size_t(e)];
              if (!stamps.first_time(f)) continue;
              const TrianglePlanes& t = planes_[size_t(f)];
              const Closest q = closest_on_triangle(p, t.v[0], t.v[1], t.v[2]);
              const double d = (q.point - p).norm();
              if (d < best) best = d, best_feature = q.feature, best_face = f;
            }
          }
    if (best <= r || r >= border_edge_m_ || r > reach_m_) break;
  }
  if (best_face < 0 || best_feature == kFace || !(border_[size_t(best_face)] >> best_feature & 1u)) return false;
  return best <= longest_edge(planes_[size_t(best_face)]);
}

bool SurfaceCrossings::beneath(const Eigen::Vector3d& p, const Eigen::Vector3d& centre) const {
  Eigen::Vector3d out = p - centre;
  if (out.norm() == 0) out = Eigen::Vector3d::UnitY();
  out.normalize();
  // Turned by a little more each time the ray meets an edge or a vertex.
  for (int attempt = 0; attempt < 8; ++attempt) {
    const Eigen::Vector3d dir = (out + 1e-3 * attempt * Eigen::Vector3d(0.577, 0.331, -0.747)).normalized();
    const int n = crossings(p, p + reach_m_ * dir);
    if (n >= 0) return n % 2 == 1 && !beside_border(p);
  }
  return false;
}

}  // namespace hairlod
