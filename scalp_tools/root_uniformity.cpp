#include "scalp_tools/root_uniformity.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "geometry/tri_mesh.h"

namespace hairlod {
namespace {

struct Grid {
  double cell;
  Eigen::Vector3d origin;
  std::unordered_map<long long, std::vector<int>> cells;
  long long key(const Eigen::Vector3i& c) const {
    return (static_cast<long long>(c.x()) * 2097152 + c.y()) * 2097152 + c.z();
  }
  Eigen::Vector3i index(const Eigen::Vector3d& p) const {
    return ((p - origin) / cell).array().floor().cast<int>();
  }
};

}  // namespace

std::vector<double> nearest_neighbour_distances(const std::vector<Eigen::Vector3d>& pts) {
  const int n = static_cast<int>(pts.size());
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  const Bounds3 box = bounds(pts);
  // About two points per cell on a surface: cell ~ sqrt(area / n), area ~ extent^2.
  const Eigen::Vector3d e = box.extent();
  const double area_guess = std::max({e.x() * e.y(), e.y() * e.z(), e.x() * e.z(), 1e-30});
  Grid g{std::max(std::sqrt(2 * area_guess / n), 1e-12), box.min, {}};
  for (int i = 0; i < n; ++i) g.cells[g.key(g.index(pts[i]))].push_back(i);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3i c = g.index(pts[i]);
    // After ring r, every unscanned point is at least r cells away.
    double best2 = 1e300;
    for (int ring = 0; ring < 1'000'000; ++ring) {
      for (int dx = -ring; dx <= ring; ++dx)
        for (int dy = -ring; dy <= ring; ++dy)
          for (int dz = -ring; dz <= ring; ++dz) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;
            auto it = g.cells.find(g.key(c + Eigen::Vector3i(dx, dy, dz)));
            if (it == g.cells.end()) continue;
            for (int j : it->second)
              if (j != i) best2 = std::min(best2, (pts[j] - pts[i]).squaredNorm());
          }
      if (best2 <= (ring * g.cell) * (ring * g.cell)) break;
    }
    d[i] = std::sqrt(best2);
  }
  return d;
}

Uniformity uniformity(const std::vector<Eigen::Vector3d>& points, double area_m2) {
  Uniformity u;
  const int n = static_cast<int>(points.size());
  if (n < 2 || area_m2 <= 0) return u;
  const std::vector<double> d = nearest_neighbour_distances(points);
  const double mean = std::accumulate(d.begin(), d.end(), 0.0) / n;
  double var = 0;
  for (double x : d) var += (x - mean) * (x - mean);
  u.mean_nn_m = mean;
  u.nn_cv = std::sqrt(var / n) / mean;
  u.clark_evans = mean / (0.5 * std::sqrt(area_m2 / n));
  u.min_dist_ratio = *std::min_element(d.begin(), d.end()) / std::sqrt(2 * area_m2 / (std::sqrt(3.0) * n));
  return u;
}

}  // namespace hairlod
