#include "sim/lod/guide_interpolation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <unordered_map>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/parallel_for.h"
#include "core/seeded_rng.h"
#include "sim/lod/hair_geometry.h"

namespace hairlod {

std::vector<Eigen::Vector3f> seeded_render_roots(const std::vector<Eigen::Vector3d>& roots, int count, uint64_t seed) {
  std::vector<int> order(roots.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng = seeded_rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(std::min(order.size(), size_t(std::max(count, 0))));
  std::vector<Eigen::Vector3f> out;
  for (const int r : order) out.push_back(roots[size_t(r)].cast<float>());
  return out;
}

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

namespace {

// Every guide's shape at the render points, the same for all strands tied to
// it: shape[g n + k] = g[k'] - g[0], linear between the two guide masses at
// k' = k (ng - 1) / (n - 1). Made once a frame (guides x n points), so a
// render point is its root plus three weighted shapes.
void guide_shapes(const GuideTies& t, const std::vector<Eigen::Vector3f>& guides, std::vector<Eigen::Vector3f>& shape,
                  int threads) {
  const int n = t.render_points, ng = t.guide_masses, count = int(guides.size()) / ng;
  // Where each render point falls between guide masses: the caller's own
  // (sized once), named by reference for the workers (a thread_local named
  // in the loop would be each worker's).
  thread_local std::vector<int> lower_storage;
  thread_local std::vector<float> frac_storage;
  std::vector<int>& lower = lower_storage;
  std::vector<float>& frac = frac_storage;
  lower.resize(size_t(n)), frac.resize(size_t(n));
  for (int k = 0; k < n; ++k) {
    const float s = float(k) * float(ng - 1) / float(n - 1);
    lower[size_t(k)] = std::min(int(s), ng - 2);
    frac[size_t(k)] = s - float(lower[size_t(k)]);
  }
  shape.resize(size_t(count) * size_t(n));
  parallel_ranges(threads, count, 256, [&](int first, int last) {
    for (int g = first; g < last; ++g) {
      const Eigen::Vector3f* b = guides.data() + size_t(g) * size_t(ng);
      for (int k = 0; k < n; ++k) {
        const int l = lower[size_t(k)];
        const float f = frac[size_t(k)];
        shape[size_t(g) * size_t(n) + size_t(k)] = (1 - f) * b[l] + f * b[l + 1] - b[0];
      }
    }
  });
}

// Render strand r's points into p[0 .. n).
void strand_points(const GuideTies& t, const std::vector<Eigen::Vector3f>& shape, const Eigen::Isometry3f& pose, int r,
                   Eigen::Vector3f* p) {
  const size_t n = size_t(t.render_points);
  const Eigen::Vector3f root = pose * t.root[size_t(r)];
  const auto& gi = t.guide[size_t(r)];
  const auto& w = t.weight[size_t(r)];
  // As packed floats, 3 n of them: float j is root[j % 3] + w0 a[j] + w1 b[j] + w2 c[j].
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "points are packed floats");
  const float *a = shape[size_t(gi[0]) * n].data(), *b = shape[size_t(gi[1]) * n].data(),
              *c = shape[size_t(gi[2]) * n].data();
  float* out = p->data();
  const size_t floats = 3 * n;
  size_t j = 0;
#if defined(__SSE2__)
  // Twelve floats (four points) at a time, in the scalar order of operations
  // (the same floats); the root's components repeat every three lanes.
  const __m128 wa = _mm_set1_ps(w[0]), wb = _mm_set1_ps(w[1]), wc = _mm_set1_ps(w[2]);
  const __m128 at[3] = {_mm_setr_ps(root.x(), root.y(), root.z(), root.x()),
                        _mm_setr_ps(root.y(), root.z(), root.x(), root.y()),
                        _mm_setr_ps(root.z(), root.x(), root.y(), root.z())};
  for (; j + 12 <= floats; j += 12)
    for (size_t q = 0; q < 3; ++q) {
      const size_t o = j + 4 * q;
      const __m128 sum = _mm_add_ps(_mm_add_ps(_mm_add_ps(at[q], _mm_mul_ps(wa, _mm_loadu_ps(a + o))),
                                               _mm_mul_ps(wb, _mm_loadu_ps(b + o))),
                                    _mm_mul_ps(wc, _mm_loadu_ps(c + o)));
      _mm_storeu_ps(out + o, sum);
    }
#endif
  for (; j < floats; ++j) out[j] = root[Eigen::Index(j % 3)] + w[0] * a[j] + w[1] * b[j] + w[2] * c[j];
}

}  // namespace

void interpolate_strands(const GuideTies& t, const std::vector<Eigen::Vector3f>& guides, const Eigen::Isometry3f& pose,
                         std::vector<Eigen::Vector3f>& out, int threads) {
  const int n = t.render_points;
  out.resize(t.strands() * size_t(n));
  if (n < 2 || t.guide_masses < 2) return;
  thread_local std::vector<Eigen::Vector3f> shape_storage;  // sized once
  std::vector<Eigen::Vector3f>& shape = shape_storage;      // the caller's, for the workers too
  guide_shapes(t, guides, shape, threads);
  parallel_ranges(threads, int(t.strands()), 64, [&](int first, int last) {
    for (int r = first; r < last; ++r) strand_points(t, shape, pose, r, out.data() + size_t(r) * size_t(n));
  });
}

void interpolate_strand_lines(const GuideTies& t, const std::vector<Eigen::Vector3f>& guides,
                              const Eigen::Isometry3f& pose, float* vertices, int threads) {
  const int n = t.render_points;
  if (n < 2 || t.guide_masses < 2) return;
  thread_local std::vector<Eigen::Vector3f> shape_storage;  // sized once
  std::vector<Eigen::Vector3f>& shape = shape_storage;      // the caller's, for the workers too
  guide_shapes(t, guides, shape, threads);
  parallel_ranges(threads, int(t.strands()), 64, [&](int first, int last) {
    thread_local std::vector<Eigen::Vector3f> p;  // one strand's points, then its lines (sized once a thread)
    p.resize(size_t(n));
    for (int r = first; r < last; ++r) {
      strand_points(t, shape, pose, r, p.data());
      write_strand_line_vertices(p.data(), n, vertices + size_t(r) * size_t(n) * 6);
    }
  });
}

}  // namespace hairlod
