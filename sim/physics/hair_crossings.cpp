#include "sim/physics/hair_crossings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "collision/ccd.h"

namespace hairlod {
namespace {

using Vec3 = Eigen::Vector3d;

struct Swept {
  Vec3 lo, hi;
};

// The swept box of segment (i - 1, i): its two ends at the start and the end.
Swept swept_segment(const HairState& s, const std::vector<Vec3>& start, size_t i) {
  Swept b{start[i - 1], start[i - 1]};
  for (const Vec3& x : {start[i], s.x[i - 1], s.x[i]}) b.lo = b.lo.cwiseMin(x), b.hi = b.hi.cwiseMax(x);
  return b;
}

// Candidate pairs: segments (by their second mass) of different strands whose swept boxes overlap,
// through a uniform grid of cell h; each pair once (tested in the cell of its overlap's low corner).
struct GridEntry {
  std::uint64_t cell;
  int segment;
};

std::uint64_t cell_key(long x, long y, long z) {
  const auto w = [](long c) { return std::uint64_t(c + (1L << 20)) & ((1ULL << 21) - 1); };
  return w(x) | (w(y) << 21) | (w(z) << 42);
}

std::vector<std::pair<int, int>> candidate_pairs(const HairState& s, const std::vector<Swept>& boxes,
                                                 const std::vector<int>& segments, const std::vector<char>& active) {
  std::vector<std::pair<int, int>> pairs;
  if (segments.empty()) return pairs;
  // Cell size: the 90th percentile of the boxes' largest extents, at least a rest length.
  std::vector<double> extent;
  extent.reserve(segments.size());
  for (const int i : segments) extent.push_back((boxes[size_t(i)].hi - boxes[size_t(i)].lo).maxCoeff());
  std::nth_element(extent.begin(), extent.begin() + long(extent.size() * 9 / 10), extent.end());
  const double h = std::max(extent[extent.size() * 9 / 10], s.rest_length_m);
  Vec3 origin = boxes[size_t(segments[0])].lo;
  for (const int i : segments) origin = origin.cwiseMin(boxes[size_t(i)].lo);
  const auto cell_of = [&](const Vec3& x) { return ((x - origin) / h).array().floor().cast<long>().eval(); };
  std::vector<GridEntry> entries;
  for (const int i : segments) {
    const auto lo = cell_of(boxes[size_t(i)].lo), hi = cell_of(boxes[size_t(i)].hi);
    for (long x = lo[0]; x <= hi[0]; ++x)
      for (long y = lo[1]; y <= hi[1]; ++y)
        for (long z = lo[2]; z <= hi[2]; ++z) entries.push_back({cell_key(x, y, z), i});
  }
  std::sort(entries.begin(), entries.end(), [](const GridEntry& a, const GridEntry& b) { return a.cell < b.cell; });
  const int m = s.masses_per_strand;
  for (size_t a = 0; a < entries.size();) {
    size_t b = a;
    while (b < entries.size() && entries[b].cell == entries[a].cell) ++b;
    for (size_t p = a; p < b; ++p)
      for (size_t q = p + 1; q < b; ++q) {
        const int i = entries[p].segment, j = entries[q].segment;
        if (i / m == j / m || !(active[size_t(i / m)] || active[size_t(j / m)])) continue;
        const Swept &bi = boxes[size_t(i)], &bj = boxes[size_t(j)];
        if ((bi.lo.array() > bj.hi.array()).any() || (bj.lo.array() > bi.hi.array()).any()) continue;
        const auto c = cell_of(bi.lo.cwiseMax(bj.lo));
        if (cell_key(c[0], c[1], c[2]) != entries[a].cell) continue;
        pairs.push_back({std::min(i, j), std::max(i, j)});
      }
    a = b;
  }
  return pairs;
}

}  // namespace

CrossingStats prevent_crossings(HairState& s, const std::vector<Vec3>& start, const Eigen::Isometry3d& head_step) {
  CrossingStats stats;
  const int m = s.masses_per_strand, strands = s.strands();
  if (strands < 2) return stats;
  std::vector<int> segments;
  for (int i = 0; i < int(s.x.size()); ++i)
    if (!s.is_root(size_t(i))) segments.push_back(i);
  std::vector<Swept> boxes(s.x.size());
  std::vector<char> active(size_t(strands), 1);  // strands whose motion changed since the last round
  std::vector<double> keep(static_cast<size_t>(strands));  // fraction of the move each strand keeps this round
  // Rounds past kCrossingRounds stop every strand still meeting another (at most one round a strand:
  // each stops one more, and strands at their start cannot meet each other).
  for (int round = 0; round <= kCrossingRounds + strands; ++round) {
    for (const int i : segments) boxes[size_t(i)] = swept_segment(s, start, size_t(i));
    const std::vector<std::pair<int, int>> pairs = candidate_pairs(s, boxes, segments, active);
    std::fill(keep.begin(), keep.end(), 1.0);
    int contacts = 0;
    for (const auto& [i, j] : pairs) {
      const EdgeEdgeQuery q{{start[size_t(i - 1)], s.x[size_t(i - 1)]}, {start[size_t(i)], s.x[size_t(i)]},
                            {start[size_t(j - 1)], s.x[size_t(j - 1)]}, {start[size_t(j)], s.x[size_t(j)]}};
      const CcdResult r = edge_edge_ccd(q);
      if (!r.contact) continue;
      ++contacts;
      const double f = round < kCrossingRounds ? 0.5 * r.toi_s : 0.0;
      for (const int k : {i / m, j / m}) keep[size_t(k)] = std::min(keep[size_t(k)], f);
    }
    if (round == 0) stats.candidates = int(pairs.size()), stats.contacts = contacts;
    stats.rounds = round + 1, stats.left = contacts;
    if (contacts == 0) break;
    for (int k = 0; k < strands; ++k) {
      active[size_t(k)] = keep[size_t(k)] < 1;
      if (!active[size_t(k)]) continue;
      stats.stopped += keep[size_t(k)] == 0;
      for (int i = k * m + 1; i < (k + 1) * m; ++i) {
        const Vec3 carried = head_step * start[size_t(i)];
        s.x[size_t(i)] = carried + keep[size_t(k)] * (s.x[size_t(i)] - carried);
        s.v[size_t(i)] *= keep[size_t(k)];
      }
      // Part way back the segments are chords of the turn: each mass back at rest length from its
      // parent, towards where it is (the next round checks the result).
      if (keep[size_t(k)] > 0)
        for (int i = k * m + 1; i < (k + 1) * m; ++i) {
          const Vec3 d = s.x[size_t(i)] - s.x[size_t(i - 1)];
          const double len = d.norm();
          if (len > 0) s.x[size_t(i)] = s.x[size_t(i - 1)] + (s.rest_length_m / len) * d;
        }
    }
  }
  return stats;
}

}  // namespace hairlod
