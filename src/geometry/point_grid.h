#pragma once
// Nearest point within a radius, over a fixed set of points binned into a
// dense uniform grid over their bounds (3x3x3 cells per query). Cells are as
// wide as the radius, or wider where the points spread over more than 128
// radii, so the grid never holds more than 129^3 cells (a hostile file with
// two specks a kilometre apart costs no memory).
#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3d>& points, double radius) : points_(points), radius_(radius) {
    const Bounds3 b = bounds(points);
    origin_ = b.min;
    cell_ = std::max(radius, b.extent().maxCoeff() / 128);
    for (int k = 0; k < 3; ++k) dims_[k] = std::clamp(static_cast<int>(b.extent()[k] / cell_) + 1, 1, 129);
    std::vector<int> count(static_cast<size_t>(dims_[0]) * dims_[1] * dims_[2] + 1, 0);
    for (const auto& p : points) ++count[index(cell(p)) + 1];
    for (size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    start_ = count;
    order_.resize(points.size());
    for (int i = 0; i < static_cast<int>(points.size()); ++i) order_[count[index(cell(points[i]))]++] = i;
  }

  // Index of the nearest point within the radius of q, or -1.
  int nearest(const Eigen::Vector3d& q) const {
    const Eigen::Vector3i c = cell(q);
    int best = -1;
    double best_d2 = radius_ * radius_;
    for (int x = std::max(0, c.x() - 1); x <= std::min(dims_[0] - 1, c.x() + 1); ++x)
      for (int y = std::max(0, c.y() - 1); y <= std::min(dims_[1] - 1, c.y() + 1); ++y)
        for (int z = std::max(0, c.z() - 1); z <= std::min(dims_[2] - 1, c.z() + 1); ++z) {
          const size_t i = index({x, y, z});
          for (int k = start_[i]; k < start_[i + 1]; ++k) {
            const double d2 = (points_[order_[k]] - q).squaredNorm();
            if (d2 < best_d2) best_d2 = d2, best = order_[k];
          }
        }
    return best;
  }

 private:
  // Cell of p, clamped one cell beyond the grid so far-off queries find nothing.
  Eigen::Vector3i cell(const Eigen::Vector3d& p) const {
    Eigen::Vector3i c;
    for (int k = 0; k < 3; ++k)
      c[k] = static_cast<int>(std::clamp(std::floor((p[k] - origin_[k]) / cell_), -2.0, dims_[k] + 1.0));
    return c;
  }
  size_t index(const Eigen::Vector3i& c) const {
    return (static_cast<size_t>(std::clamp(c.x(), 0, dims_[0] - 1)) * dims_[1] + std::clamp(c.y(), 0, dims_[1] - 1)) *
               dims_[2] + std::clamp(c.z(), 0, dims_[2] - 1);
  }
  const std::vector<Eigen::Vector3d>& points_;
  double radius_, cell_ = 1;
  Eigen::Vector3d origin_;
  int dims_[3] = {1, 1, 1};
  std::vector<int> start_, order_;
};

}  // namespace hairlod
