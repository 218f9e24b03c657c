#pragma once
// An approximate point-scalp test: signed distance to the scalp sampled on a
// uniform grid (cell size a parameter) over the scalp's box grown by a
// margin, trilinearly interpolated.
//   Distances are exact point-triangle distances (Ericson 5.1.5), computed
//   only in a narrow band of max(thickness, tolerance) + 2 cells around the
//   surface: a query in the shell has its eight cell corners within
//   shell + sqrt(3) cells. Grid points beyond the band are 'far'; the grid
//   is stored in 4^3-point bricks allocated only where the band is.
//   Sign (outward positive) from the angle-weighted pseudo-normal of the
//   nearest feature, face, edge or vertex (Baerentzen and Aanaes 2005), so
//   points in front of or behind a convex or concave edge get the side
//   right where a face's plane alone would not. The scalp must be welded
//   (shared vertices): edges with one face are its boundary.
//   A grid point whose nearest point is on the scalp's boundary is marked
//   outside the scalp.
// A query hits when the interpolated distance s satisfies -thickness <= s <=
// tolerance (point_scalp.h) and all eight corners of its cell are over the
// scalp (in the band, nearest point not on the boundary). face is that of
// the nearest grid corner, normal that face's, closest = p - s normal,
// depth = -s. Its error against the exact shell test is part of the result
// (compare-collision), and shrinks with the cell size.
#include <memory>

#include "collision/point_scalp.h"

namespace hairlod {

struct SdfGridParams {
  double cell_m = 0.001;    // > 0, else hairlod::Error
  double margin_m = 0.005;  // beyond the scalp's box; outside it every query misses
};

class SdfGridCollider {
 public:
  SdfGridCollider(const TriMesh& scalp, const ShellParams& shell, const SdfGridParams& params = {});
  ~SdfGridCollider();
  SdfGridCollider(SdfGridCollider&&) noexcept;
  PointHit query(const Eigen::Vector3d& p) const;
  long long grid_points() const;  // of the whole lattice, nx ny nz
  long long band_points() const;  // with a computed distance (the narrow band)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hairlod
