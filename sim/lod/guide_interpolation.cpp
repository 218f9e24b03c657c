#include "sim/lod/guide_interpolation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/parallel_for.h"

namespace hairlod {

GuideTies tie_to_guides(const std::vector<Eigen::Vector3f>& guide_roots, int guide_masses,
                        const std::vector<Eigen::Vector3f>& render_roots, int render_points) {
  GuideTies t;
  t.guide_masses = guide_masses, t.render_points = render_points;
  if (guide_roots.empty()) return t;
  // Cells of about one guide spacing on the scalp (its box's area over the
  // guide count), keyed in a hash map.
  Eigen::AlignedBox3f box;
  for (const auto& g : guide_roots) box.extend(g);
  const Eigen::Vector3f size = box.sizes();
  const float area = std::max({size.x() * size.y(), size.y() * size.z(), size.x() * size.z(), 1e-12f});
  const float h = std::max(std::sqrt(area / float(guide_roots.size())), 1e-6f);
  const auto cell = [&](const Eigen::Vector3f& p) {
    return Eigen::Vector3i(int(std::floor((p.x() - box.min().x()) / h)), int(std::floor((p.y() - box.min().y()) / h)),
                           int(std::floor((p.z() - box.min().z()) / h)));
  };
  const auto key = [](const Eigen::Vector3i& c) {
    return (int64_t(c.x()) * 73856093) ^ (int64_t(c.y()) * 19349663) ^ (int64_t(c.z()) * 83492791);
  };
  std::unordered_map<int64_t, std::vector<int>> grid;
  for (int g = 0; g < int(guide_roots.size()); ++g) grid[key(cell(guide_roots[size_t(g)]))].push_back(g);
  const int max_ring = int(std::ceil(size.maxCoeff() / h)) + 2;
  for (const auto& r : render_roots) {
    std::array<int, 3> best{-1, -1, -1};
    std::array<float, 3> d2{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::infinity()};
    const auto consider = [&](int g) {  // keeps the three nearest, nearest first
      const float d = (guide_roots[size_t(g)] - r).squaredNorm();
      if (std::find(best.begin(), best.end(), g) != best.end()) return;  // seen (hash collisions)
      for (int k = 0; k < 3; ++k)
        if (d < d2[size_t(k)]) {
          for (int m = 2; m > k; --m) d2[size_t(m)] = d2[size_t(m - 1)], best[size_t(m)] = best[size_t(m - 1)];
          d2[size_t(k)] = d, best[size_t(k)] = g;
          return;
        }
    };
    const Eigen::Vector3i c = cell(r);
    // Rings of cells outwards until the third nearest is nearer than the
    // ring's inner distance.
    for (int ring = 0; ring <= max_ring; ++ring) {
      if (best[2] >= 0 && d2[2] <= std::pow(float(ring - 1) * h, 2.f)) break;
      for (int dz = -ring; dz <= ring; ++dz)
        for (int dy = -ring; dy <= ring; ++dy)
          for (int dx = -ring; dx <= ring; ++dx) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;  // the ring's shell only
            const auto it = grid.find(key(c + Eigen::Vector3i(dx, dy, dz)));
            if (it == grid.end()) continue;
            for (const int g : it->second) consider(g);
          }
    }
    if (best[2] < 0)  // far outside the guides' box (or fewer than three guides): every guide
      for (int g = 0; g < int(guide_roots.size()); ++g) consider(g);
    for (int k = 1; k < 3; ++k)
      if (best[size_t(k)] < 0) best[size_t(k)] = best[0], d2[size_t(k)] = d2[0];
    // Inverse distance weights; on a guide's root that guide alone.
    std::array<float, 3> w{};
    if (d2[0] == 0) {
      w = {1, 0, 0};
    } else {
      float sum = 0;
      for (int k = 0; k < 3; ++k) sum += (w[size_t(k)] = 1 / std::sqrt(d2[size_t(k)]));
      for (float& x : w) x /= sum;
    }
    t.root.push_back(r), t.guide.push_back(best), t.weight.push_back(w);
  }
  return t;
}

void interpolate_strands(const GuideTies& t, const std::vector<Eigen::Vector3f>& guides, const Eigen::Isometry3f& pose,
                         std::vector<Eigen::Vector3f>& out, int threads) {
  const int n = t.render_points, ng = t.guide_masses;
  out.resize(t.strands() * size_t(n));
  if (n < 2 || ng < 2) return;
  // Each render point's place between two guide masses, the same for all strands.
  std::vector<int> lower(static_cast<size_t>(n));
  std::vector<float> frac(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const float s = float(k) * float(ng - 1) / float(n - 1);
    lower[size_t(k)] = std::min(int(s), ng - 2);
    frac[size_t(k)] = s - float(lower[size_t(k)]);
  }
  const Eigen::Vector3f* const g = guides.data();
  Eigen::Vector3f* const o = out.data();
  parallel_ranges(threads, int(t.strands()), 64, [&](int first, int last) {
    for (int r = first; r < last; ++r) {
      const Eigen::Vector3f root = pose * t.root[size_t(r)];
      const auto& gi = t.guide[size_t(r)];
      const auto& wi = t.weight[size_t(r)];
      const Eigen::Vector3f* b[3];
      for (int i = 0; i < 3; ++i) b[i] = g + size_t(gi[size_t(i)]) * size_t(ng);
      for (int k = 0; k < n; ++k) {
        const int l = lower[size_t(k)];
        const float f = frac[size_t(k)];
        Eigen::Vector3f p = root;
        for (int i = 0; i < 3; ++i) p += wi[size_t(i)] * ((1 - f) * b[i][l] + f * b[i][l + 1] - b[i][0]);
        o[size_t(r) * size_t(n) + size_t(k)] = p;
      }
    }
  });
}

}  // namespace hairlod
