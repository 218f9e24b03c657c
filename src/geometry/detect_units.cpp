#include "geometry/detect_units.h"

#include <algorithm>
#include <cmath>

namespace hairlod {
namespace {

// X-range of the plane y = y0 cutting triangle (a, b, c); false if it misses.
bool cut_x_range(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 double y0, double& lo, double& hi) {
  const Eigen::Vector3d* p[3] = {&a, &b, &c};
  bool hit = false;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& u = *p[k];
    const Eigen::Vector3d& v = *p[(k + 1) % 3];
    if ((u.y() - y0) * (v.y() - y0) > 0) continue;
    const double dy = v.y() - u.y();
    const double t = dy == 0 ? 0.0 : (y0 - u.y()) / dy;
    const double x = u.x() + t * (v.x() - u.x());
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    hit = true;
  }
  return hit;
}

// Widths of `n` cross-sections at depths top - H*i/n, i = 1..n.
std::vector<double> width_profile(const TriMesh& mesh, int n, double& step) {
  const Bounds3 box = bounds(mesh.vertices);
  const double top = box.max.y();
  step = box.extent().y() / n;
  std::vector<double> lo(n + 1, 1e300), hi(n + 1, -1e300), width(n + 1, 0.0);
  if (step <= 0) return width;
  for (const auto& f : mesh.faces) {
    const auto &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
    const int i0 = std::max(1, static_cast<int>(std::ceil((top - ymax) / step)));
    const int i1 = std::min(n, static_cast<int>(std::floor((top - ymin) / step)));
    for (int i = i0; i <= i1; ++i) cut_x_range(a, b, c, top - i * step, lo[i], hi[i]);
  }
  for (int i = 1; i <= n; ++i) width[i] = hi[i] >= lo[i] ? hi[i] - lo[i] : 0.0;
  return width;
}

}  // namespace

double cross_section_width(const TriMesh& mesh, double depth) {
  const double y0 = bounds(mesh.vertices).max.y() - depth;
  double lo = 1e300, hi = -1e300;
  for (const auto& f : mesh.faces)
    cut_x_range(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]], y0, lo, hi);
  return hi >= lo ? hi - lo : 0.0;
}

// A sphere's cross-section at depth d is 2 sqrt(d (D - d)): wider than 2d
// above d = D/2, where it is the full breadth D, and narrower below. The
// first depth where the section is no wider than twice its depth is that
// point on a head of any scale. A skull is taller than it is broad, so the
// breadth is taken as the widest section between the top and twice that
// depth, which reaches ear level and stays above the shoulders of a bust.
double estimate_head_breadth(const TriMesh& mesh, const UnitDetectParams& params) {
  double step = 0;
  const std::vector<double> w = width_profile(mesh, params.slices, step);
  int fixed = params.slices;
  for (int i = 1; i <= params.slices; ++i)
    if (w[i] <= 2.0 * i * step) { fixed = i; break; }
  double breadth = 0;
  for (int i = 1; i <= std::min(params.slices, 2 * fixed); ++i) breadth = std::max(breadth, w[i]);
  return breadth;
}

UnitGuess detect_units(const TriMesh& mesh, const UnitDetectParams& params) {
  UnitGuess g;
  g.head_breadth = estimate_head_breadth(mesh, params);
  g.misfit = 1e300;
  for (LengthUnit u : kAllUnits) {
    const double metres = g.head_breadth * metres_per_unit(u);
    const double misfit = std::abs(std::log(metres / params.adult_head_breadth_m));
    if (misfit < g.misfit) {
      g.misfit = misfit;
      g.unit = u;
      g.head_breadth_m = metres;
    }
  }
  return g;
}

}  // namespace hairlod
