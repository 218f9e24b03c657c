#pragma once
// A uniform grid of face lists: cell (i, j, k) lists every face whose box
// overlaps it (or, with a caller's test, every such face whose region may
// meet it). A query box meets the cells its own box covers; every face
// whose box (region) overlaps the query box is offered (some more than
// once, some that do not overlap), so a caller that tests what it is
// offered and keeps an idempotent best answer sees every face a box tree
// would offer. Cells come from one monotone map, floor((x - origin) /
// cell), for faces and queries alike, so overlapping boxes always share a
// cell. Header-only, the broad phase of the swept collider
// (swept_point_scalp.h) when the faces are a surface the queries hug: hair
// resting on the scalp sits inside most boxes of a tree's upper levels,
// while here it costs one or two cells.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hairlod {

struct FaceGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double inv_cell = 1;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  std::vector<int> first;  // cell c's faces: faces[first[c], first[c + 1])
  std::vector<int> faces;
  // Bit c % 64 of word c / 64: cell c lists a face. 64 times smaller than
  // `first`, so a query that meets empty cells (most of a hair's masses, off
  // the surface) reads memory that stays in cache.
  std::vector<uint64_t> occupied;
  bool any(int c) const { return (occupied[size_t(c) >> 6] >> (c & 63)) & 1; }

  // Cell index range [lo, hi] of a box along each axis, clamped to the grid;
  // false when the box misses the grid. u = (x - origin) / cell is compared
  // before it is truncated, and truncation is floor for u >= 0.
  bool cells_of(const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max, Eigen::Vector3i& lo,
                Eigen::Vector3i& hi) const {
    for (int a = 0; a < 3; ++a) {
      const double l = (box_min[a] - origin[a]) * inv_cell, h = (box_max[a] - origin[a]) * inv_cell;
      if (!(h >= 0 && l < dims[a])) return false;  // also false for NaN
      lo[a] = l < 0 ? 0 : int(l);
      hi[a] = h < dims[a] ? int(h) : dims[a] - 1;
    }
    return true;
  }
  int cell(int i, int j, int k) const { return (k * dims.y() + j) * dims.x() + i; }
};

// boxes[f]: face f's box. cell_m: the cell edge; the grid holds at most
// max_cells cells (the edge grows to fit). keep(f, cell_box), when given,
// may drop face f from a cell its box meets (a caller's own test of the
// face's region against the cell; it must keep every cell the region
// meets, with the cell box's rounding).
template <class Keep>
FaceGrid build_face_grid(const std::vector<Eigen::AlignedBox3d>& boxes, double cell_m, Keep keep,
                         long long max_cells = 1 << 21) {
  FaceGrid g;
  if (boxes.empty()) return g;
  Eigen::AlignedBox3d all;
  for (const auto& b : boxes) all.extend(b);
  const Eigen::Vector3d size = all.sizes();
  double cell = cell_m;
  const auto count = [&](double c) {
    return (std::floor(size.x() / c) + 1) * (std::floor(size.y() / c) + 1) * (std::floor(size.z() / c) + 1);
  };
  while (count(cell) > double(max_cells)) cell *= 1.25;
  g.origin = all.min(), g.inv_cell = 1 / cell;
  for (int a = 0; a < 3; ++a) g.dims[a] = int(std::floor(size[a] * g.inv_cell)) + 1;
  const int cells = g.dims.prod();
  // Two passes: count per cell, then fill (CSR); keep's answers are taken
  // in the first and replayed in the second.
  std::vector<int> fill(size_t(cells) + 1, 0);
  std::vector<bool> kept;
  for (int pass = 0; pass < 2; ++pass) {
    size_t asked = 0;
    for (int f = 0; f < int(boxes.size()); ++f) {
      Eigen::Vector3i lo, hi;
      g.cells_of(boxes[size_t(f)].min(), boxes[size_t(f)].max(), lo, hi);
      for (int k = lo.z(); k <= hi.z(); ++k)
        for (int j = lo.y(); j <= hi.y(); ++j)
          for (int i = lo.x(); i <= hi.x(); ++i) {
            if (pass == 0) {
              const Eigen::Vector3d c0 = g.origin + cell * Eigen::Vector3d(i, j, k);
              kept.push_back(keep(f, Eigen::AlignedBox3d(c0, c0 + Eigen::Vector3d::Constant(cell))));
            }
            if (!kept[asked++]) continue;
            const int c = g.cell(i, j, k);
            if (pass == 0) ++fill[size_t(c) + 1];
            else g.faces[size_t(fill[size_t(c)]++)] = f;
          }
    }
    if (pass == 0) {
      for (int c = 0; c < cells; ++c) fill[size_t(c) + 1] += fill[size_t(c)];
      g.first = fill;
      g.faces.assign(size_t(fill[size_t(cells)]), 0);
      g.occupied.assign((size_t(cells) + 63) / 64, 0);
      for (int c = 0; c < cells; ++c)
        if (fill[size_t(c) + 1] > fill[size_t(c)]) g.occupied[size_t(c) >> 6] |= uint64_t(1) << (c & 63);
    }
  }
  return g;
}

// Every face in every cell its box meets.
inline FaceGrid build_face_grid(const std::vector<Eigen::AlignedBox3d>& boxes, double cell_m,
                                long long max_cells = 1 << 21) {
  return build_face_grid(boxes, cell_m, [](int, const Eigen::AlignedBox3d&) { return true; }, max_cells);
}

}  // namespace hairlod
