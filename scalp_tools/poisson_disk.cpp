#include "scalp_tools/poisson_disk.h"

#include <cmath>
#include <queue>
#include <unordered_map>

#include "geometry/tri_mesh.h"

namespace hairlod {

std::vector<Eigen::Vector3d> eliminate_to_poisson_disk(const std::vector<Eigen::Vector3d>& pts, long long count,
                                                       double area_m2) {
  const int m = static_cast<int>(pts.size());
  if (count >= m) return pts;
  const double r2 = 2 * std::sqrt(area_m2 / (2 * std::sqrt(3.0) * count));  // 2 r_max
  // Neighbours within 2 r_max through a grid of that cell size.
  const Eigen::Vector3d origin = bounds(pts).min;
  auto cell = [&](const Eigen::Vector3d& p) { return Eigen::Vector3i(((p - origin) / r2).array().floor().cast<int>()); };
  auto key = [](const Eigen::Vector3i& c) { return (static_cast<long long>(c.x()) * 2097152 + c.y()) * 2097152 + c.z(); };
  std::unordered_map<long long, std::vector<int>> grid;
  for (int i = 0; i < m; ++i) grid[key(cell(pts[i]))].push_back(i);
  std::vector<std::vector<std::pair<int, double>>> near(m);
  std::vector<double> weight(m, 0.0);
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector3i c = cell(pts[i]);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j == i) continue;
            const double d = (pts[i] - pts[j]).norm();
            if (d >= r2) continue;
            const double w = std::pow(1 - d / r2, 8);
            near[i].push_back({j, w});
            weight[i] += w;
          }
        }
  }
  // Max-heap with lazy deletion: stale entries are skipped.
  std::priority_queue<std::pair<double, int>> heap;
  for (int i = 0; i < m; ++i) heap.emplace(weight[i], i);
  std::vector<char> removed(m, 0);
  long long left = m;
  while (left > count && !heap.empty()) {
    auto [w, i] = heap.top();
    heap.pop();
    if (removed[i] || w != weight[i]) continue;
    removed[i] = 1;
    --left;
    for (const auto& [j, wij] : near[i])
      if (!removed[j]) {
        weight[j] -= wij;
        heap.emplace(weight[j], j);
      }
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(count);
  for (int i = 0; i < m; ++i)
    if (!removed[i]) out.push_back(pts[i]);
  return out;
}

}  // namespace hairlod
