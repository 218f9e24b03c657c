#include "sim/physics/hair_crossings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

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
                                                 const std::vector<int>& segments) {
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
        if (i / m == j / m) continue;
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

CrossingStats prevent_crossings(HairState& s, const std::vector<Vec3>& start, const Eigen::Isometry3d& head_step,
                                double dt) {
  CrossingStats stats;
  const int m = s.masses_per_strand, strands = s.strands();
  if (strands < 2) return stats;
  std::vector<int> segments;
  for (int i = 0; i < int(s.x.size()); ++i)
    if (!s.is_root(size_t(i))) segments.push_back(i);
  std::vector<Vec3> carried(s.x.size());
  for (size_t i = 0; i < s.x.size(); ++i) carried[i] = head_step * start[i];
  // Reach: each segment's box over its start, its end and its carried start holds both sweeps it
  // can have (to where the step put it, or to its carried start), so the pairs are found once.
  std::vector<Swept> reach(s.x.size());
  for (const int i : segments) {
    Swept b = swept_segment(s, start, size_t(i));
    for (const Vec3& x : {carried[size_t(i - 1)], carried[size_t(i)]}) b.lo = b.lo.cwiseMin(x), b.hi = b.hi.cwiseMax(x);
    reach[size_t(i)] = b;
  }
  const std::vector<std::pair<int, int>> pairs = candidate_pairs(s, reach, segments);
  stats.candidates = int(pairs.size());
  std::vector<std::vector<int>> pairs_of(static_cast<size_t>(strands));  // each strand's pairs, by index
  for (size_t k = 0; k < pairs.size(); ++k)
    for (const int strand : {pairs[k].first / m, pairs[k].second / m}) pairs_of[size_t(strand)].push_back(int(k));
  std::vector<char> active(size_t(strands), 1), carry(size_t(strands), 0);  // moved since tested; to carry
  // Each round carries at least one more strand, and two carried strands never meet (every point of
  // both moves by one affine map, invertible for a turn under 180 degrees), so the rounds end.
  for (int round = 0; round <= strands; ++round) {
    int contacts = 0;
    std::fill(carry.begin(), carry.end(), 0);
    for (int k = 0; k < strands; ++k) {
      if (!active[size_t(k)]) continue;
      for (const int index : pairs_of[size_t(k)]) {
        const auto [i, j] = pairs[size_t(index)];
        const int other = i / m == k ? j / m : i / m;
        if (active[size_t(other)] && other < k) continue;  // tested from the other strand
        const Swept bi = swept_segment(s, start, size_t(i)), bj = swept_segment(s, start, size_t(j));
        if ((bi.lo.array() > bj.hi.array()).any() || (bj.lo.array() > bi.hi.array()).any()) continue;
        const EdgeEdgeQuery q{{start[size_t(i - 1)], s.x[size_t(i - 1)]}, {start[size_t(i)], s.x[size_t(i)]},
                              {start[size_t(j - 1)], s.x[size_t(j - 1)]}, {start[size_t(j)], s.x[size_t(j)]}};
        if (!edge_edge_ccd(q).contact) continue;
        ++contacts;
        carry[size_t(i / m)] = carry[size_t(j / m)] = 1;
      }
    }
    if (round == 0) stats.contacts = contacts;
    stats.rounds = round + 1, stats.left = contacts;
    if (contacts == 0) break;
    for (int k = 0; k < strands; ++k) {
      active[size_t(k)] = carry[size_t(k)] && s.x[size_t(k * m + 1)] != carried[size_t(k * m + 1)];
      if (!carry[size_t(k)]) continue;
      stats.stopped += active[size_t(k)];
      for (int i = k * m + 1; i < (k + 1) * m; ++i) {
        s.v[size_t(i)] = (carried[size_t(i)] - start[size_t(i)]) / dt;
        s.x[size_t(i)] = carried[size_t(i)];
      }
    }
  }
  return stats;
}

}  // namespace hairlod
