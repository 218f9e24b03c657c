#include "collision/sdf_grid.h"

#include "geometry/closest_on_triangle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/error.h"

namespace hairlod {
namespace {

// The grid is stored sparsely in bricks of 4^3 points, allocated only where
// some point lies in the narrow band.
constexpr int kBrick = 4;
constexpr int kBrickPoints = kBrick * kBrick * kBrick;

// Per grid point: the distance (during the build: its square) and the face
// it came from, or kFar (no face within the band) or kBoundary (nearest
// point on the scalp's boundary: not over the scalp).
struct Sample {
  float d = std::numeric_limits<float>::infinity();
  int face = -1;
};
constexpr int kFar = -1, kBoundary = -2;

// Angle-weighted pseudo-normals of an open mesh (Baerentzen and Aanaes
// 2005) and its boundary: per face edge (3 f + k) and per vertex.
struct Pseudonormals {
  std::vector<Eigen::Vector3d> face, edge, vertex;
  std::vector<char> edge_boundary, vertex_boundary;
};

Pseudonormals pseudonormals(const TriMesh& m) {
  const int nf = static_cast<int>(m.faces.size());
  Pseudonormals pn;
  pn.vertex.assign(m.vertices.size(), Eigen::Vector3d::Zero());
  pn.vertex_boundary.assign(m.vertices.size(), 0);
  pn.edge.assign(3 * nf, Eigen::Vector3d::Zero());
  pn.edge_boundary.assign(3 * nf, 0);
  std::vector<std::pair<std::uint64_t, int>> edges;  // (undirected key, 3 f + k)
  for (int f = 0; f < nf; ++f) {
    const auto& t = m.faces[f];
    pn.face.push_back((m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized());
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e0 = m.vertices[t[(k + 1) % 3]] - m.vertices[t[k]];
      const Eigen::Vector3d e1 = m.vertices[t[(k + 2) % 3]] - m.vertices[t[k]];
      pn.vertex[t[k]] += std::atan2(e0.cross(e1).norm(), e0.dot(e1)) * pn.face[f];  // corner angle
      const std::uint64_t lo = std::min(t[k], t[(k + 1) % 3]), hi = std::max(t[k], t[(k + 1) % 3]);
      edges.emplace_back(lo << 32 | hi, 3 * f + k);
    }
  }
  // An edge's pseudo-normal is the sum of its faces' normals (each weighted by pi).
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (; j < edges.size() && edges[j].first == edges[i].first; ++j) sum += pn.face[edges[j].second / 3];
    for (size_t k = i; k < j; ++k) {
      pn.edge[edges[k].second] = sum;
      pn.edge_boundary[edges[k].second] = j - i == 1;
    }
    if (j - i == 1) {
      const int fe = edges[i].second;
      const auto& t = m.faces[fe / 3];
      pn.vertex_boundary[t[fe % 3]] = pn.vertex_boundary[t[(fe % 3 + 1) % 3]] = 1;
    }
    i = j;
  }
  return pn;
}

}  // namespace

struct SdfGridCollider::Impl {
  ShellParams shell;
  double h = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3i n = Eigen::Vector3i::Zero();       // grid points per axis
  Eigen::Vector3i bricks = Eigen::Vector3i::Zero();  // bricks per axis
  std::vector<int> brick_of;                         // brick slot or -1 (all far)
  std::vector<Eigen::Vector3i> brick_origin;         // first grid point of each slot
  std::vector<Sample> samples;                       // slot b: [b * 64, b * 64 + 64)
  std::vector<Eigen::Vector3d> face_normal;
  long long band_points = 0;
  Sample far;  // what an unallocated brick holds

  int brick_index(int i, int j, int k) const {
    return i / kBrick + bricks.x() * (j / kBrick + bricks.y() * (k / kBrick));
  }
  static int local_index(int i, int j, int k) { return i % kBrick + kBrick * (j % kBrick + kBrick * (k % kBrick)); }

  const Sample& at(int i, int j, int k) const {
    const int b = brick_of[brick_index(i, j, k)];
    return b < 0 ? far : samples[b * kBrickPoints + local_index(i, j, k)];
  }
  Sample& allocate(int i, int j, int k) {
    int& b = brick_of[brick_index(i, j, k)];
    if (b < 0) {
      b = static_cast<int>(brick_origin.size());
      brick_origin.emplace_back(i / kBrick * kBrick, j / kBrick * kBrick, k / kBrick * kBrick);
      samples.resize(samples.size() + kBrickPoints);
    }
    return samples[b * kBrickPoints + local_index(i, j, k)];
  }
  Eigen::Vector3d point(int i, int j, int k) const { return origin + h * Eigen::Vector3d(i, j, k); }

  void scatter(const TriMesh& m, double band);
  void finish(const TriMesh& m);
};

// Every face writes its squared distance into the grid points within `band`
// of it (its box grown by the band, culled by its plane first); the nearest
// face wins, ties to the lower face.
void SdfGridCollider::Impl::scatter(const TriMesh& m, double band) {
  const double band2 = band * band;
  for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
    const Eigen::Vector3d &a = m.vertices[m.faces[f][0]], &b = m.vertices[m.faces[f][1]],
                          &c = m.vertices[m.faces[f][2]];
    const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c).array() - band, hi = a.cwiseMax(b).cwiseMax(c).array() + band;
    Eigen::Vector3i i0, i1;
    for (int k = 0; k < 3; ++k) {
      i0[k] = std::max(0, static_cast<int>(std::ceil((lo[k] - origin[k]) / h)));
      i1[k] = std::min(n[k] - 1, static_cast<int>(std::floor((hi[k] - origin[k]) / h)));
    }
    const Eigen::Vector3d& normal = face_normal[f];
    for (int k = i0.z(); k <= i1.z(); ++k)
      for (int j = i0.y(); j <= i1.y(); ++j)
        for (int i = i0.x(); i <= i1.x(); ++i) {
          const Eigen::Vector3d x = point(i, j, k);
          if (std::abs(normal.dot(x - a)) > band) continue;
          const double d2 = (x - closest_on_triangle(x, a, b, c).point).squaredNorm();
          if (d2 > band2) continue;
          Sample& s = allocate(i, j, k);
          if (static_cast<float>(d2) < s.d) s = {static_cast<float>(d2), f};
        }
  }
}

// Exact distance from the winning face, signed by the pseudo-normal of its
// nearest feature: s = sign(pn . (x - closest)) |x - closest|. Points whose
// nearest feature is on the scalp's boundary are not over the scalp.
void SdfGridCollider::Impl::finish(const TriMesh& m) {
  const Pseudonormals pn = pseudonormals(m);
  for (size_t b = 0; b < brick_origin.size(); ++b)
    for (int l = 0; l < kBrickPoints; ++l) {
      Sample& s = samples[b * kBrickPoints + l];
      if (s.face < 0) continue;
      ++band_points;
      const auto& t = m.faces[s.face];
      const Eigen::Vector3d x = point(brick_origin[b].x() + l % kBrick, brick_origin[b].y() + l / kBrick % kBrick,
                                      brick_origin[b].z() + l / (kBrick * kBrick));
      const Closest cl = closest_on_triangle(x, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
      const int fe = 3 * s.face + cl.feature - kEdge;
      const bool boundary = cl.feature < kEdge   ? pn.vertex_boundary[t[cl.feature]]
                            : cl.feature < kFace ? pn.edge_boundary[fe]
                                                 : false;
      const Eigen::Vector3d& normal = cl.feature < kEdge   ? pn.vertex[t[cl.feature]]
                                      : cl.feature < kFace ? pn.edge[fe]
                                                           : pn.face[s.face];
      const double d = (x - cl.point).norm();
      s.d = static_cast<float>(normal.dot(x - cl.point) < 0 ? -d : d);
      if (boundary) s.face = kBoundary;
    }
}

SdfGridCollider::SdfGridCollider(const TriMesh& scalp, const ShellParams& shell, const SdfGridParams& params)
    : impl_(std::make_unique<Impl>()) {
  if (!(params.cell_m > 0) || !std::isfinite(params.cell_m))
    throw Error("sdf grid: cell_m must be a positive size in metres, got " + std::to_string(params.cell_m));
  if (!(params.margin_m >= 0) || !std::isfinite(params.margin_m))
    throw Error("sdf grid: margin_m must be >= 0, got " + std::to_string(params.margin_m));
  Impl& im = *impl_;
  im.shell = shell;
  im.h = params.cell_m;
  if (scalp.faces.empty()) return;
  for (const auto& t : scalp.faces)
    im.face_normal.push_back(
        (scalp.vertices[t[1]] - scalp.vertices[t[0]]).cross(scalp.vertices[t[2]] - scalp.vertices[t[0]]).normalized());
  const Bounds3 box = bounds(scalp.vertices);
  im.origin = box.min.array() - params.margin_m;
  const Eigen::Vector3d cells = (box.extent().array() + 2 * params.margin_m) / im.h;
  if ((cells.array() + 2).prod() > 2147483647.0)  // int indices
    throw Error("sdf grid: cell_m = " + std::to_string(params.cell_m) + " m gives over 2^31 grid points");
  for (int k = 0; k < 3; ++k) {
    im.n[k] = static_cast<int>(std::ceil(cells[k])) + 1;
    im.bricks[k] = (im.n[k] + kBrick - 1) / kBrick;
  }
  im.brick_of.assign(static_cast<size_t>(im.bricks.x()) * im.bricks.y() * im.bricks.z(), -1);
  // A query whose distance is in the shell has all eight corners within
  // shell + sqrt(3) h of the surface: a band of shell + 2 h holds them.
  im.scatter(scalp, std::max(shell.thickness_m, shell.tolerance_m) + 2 * im.h);
  im.finish(scalp);
}

SdfGridCollider::~SdfGridCollider() = default;
SdfGridCollider::SdfGridCollider(SdfGridCollider&&) noexcept = default;

long long SdfGridCollider::grid_points() const {
  return static_cast<long long>(impl_->n.x()) * impl_->n.y() * impl_->n.z();
}
long long SdfGridCollider::band_points() const { return impl_->band_points; }

PointHit SdfGridCollider::query(const Eigen::Vector3d& p) const {
  const Impl& im = *impl_;
  PointHit out;
  const Eigen::Vector3d g = (p - im.origin) / im.h;
  // Inside the grid (also rejects NaN): the cell's upper corner must exist.
  for (int k = 0; k < 3; ++k)
    if (!(g[k] >= 0 && g[k] < im.n[k] - 1)) return out;
  const int i = static_cast<int>(g.x()), j = static_cast<int>(g.y()), k = static_cast<int>(g.z());
  const double fx = g.x() - i, fy = g.y() - j, fz = g.z() - k;
  const Sample* c[8];
  for (int corner = 0; corner < 8; ++corner) {
    c[corner] = &im.at(i + (corner & 1), j + (corner >> 1 & 1), k + (corner >> 2));
    if (c[corner]->face < 0) return out;  // far or beyond the scalp's boundary
  }
  // Trilinear: along x, then y, then z.
  const auto lerp = [](double u, double v, double w) { return u + w * (v - u); };
  const double s = lerp(lerp(lerp(c[0]->d, c[1]->d, fx), lerp(c[2]->d, c[3]->d, fx), fy),
                        lerp(lerp(c[4]->d, c[5]->d, fx), lerp(c[6]->d, c[7]->d, fx), fy), fz);
  if (s < -im.shell.thickness_m || s > im.shell.tolerance_m) return out;
  const int nearest = (fx >= 0.5) | (fy >= 0.5) << 1 | (fz >= 0.5) << 2;
  out.hit = true;
  out.face = c[nearest]->face;
  out.normal = im.face_normal[out.face];
  out.closest = p - s * out.normal;
  out.depth = -s;
  return out;
}

}  // namespace hairlod
