#include "sim/physics/hair_crossings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "collision/ccd.h"
#include "collision/segment_segment.h"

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

// Whether segments i and j cannot meet in the substep: the gap between their points (u on i, v on j)
// changes by the two points' relative move, at most the largest relative move of an end of i and an
// end of j (a convex combination of those); so a start distance beyond that keeps them apart. The
// margin covers the distance's rounding (a few ulps of the segments' size, segment_segment.h).
bool apart_throughout(const HairState& s, const std::vector<Vec3>& start, size_t i, size_t j) {
  double relative = 0;
  for (const size_t a : {i - 1, i})
    for (const size_t b : {j - 1, j})
      relative = std::max(relative, ((s.x[a] - start[a]) - (s.x[b] - start[b])).norm());
  const double d0 = segment_distance({start[i - 1], start[i]}, {start[j - 1], start[j]}).distance;
  return d0 > relative * (1 + 1e-9) + 1e-12 + 1e-9 * s.rest_length_m;
}

// Candidate pairs: segments (by their second mass) whose swept boxes overlap, through a uniform grid.
struct GridEntry {
  std::uint64_t cell;
  int segment;
};

std::uint64_t cell_key(long x, long y, long z) {
  const auto w = [](long c) { return std::uint64_t(c + (1L << 20)) & ((1ULL << 21) - 1); };
  return w(x) | (w(y) << 21) | (w(z) << 42);
}

// The grid: its cell size and origin from the first boxes given; more segments' boxes can be added
// (a carried strand's new sweep), old entries staying (they only cost a box test).
class SweepGrid {
 public:
  SweepGrid(const HairState& s, const std::vector<Swept>& boxes, const std::vector<int>& segments) : m_(s.masses_per_strand) {
    // Cell size: the 90th percentile of the boxes' largest extents, at least a rest length.
    std::vector<double> extent;
    extent.reserve(segments.size());
    for (const int i : segments) extent.push_back((boxes[size_t(i)].hi - boxes[size_t(i)].lo).maxCoeff());
    std::nth_element(extent.begin(), extent.begin() + long(extent.size() * 9 / 10), extent.end());
    h_ = std::max(extent[extent.size() * 9 / 10], s.rest_length_m);
    origin_ = boxes[size_t(segments[0])].lo;
    for (const int i : segments) origin_ = origin_.cwiseMin(boxes[size_t(i)].lo);
    add(boxes, segments);
  }

  void add(const std::vector<Swept>& boxes, const std::vector<int>& segments) {
    const size_t old = entries_.size();
    for (const int i : segments) {
      const auto lo = cell_of(boxes[size_t(i)].lo), hi = cell_of(boxes[size_t(i)].hi);
      for (long x = lo[0]; x <= hi[0]; ++x)
        for (long y = lo[1]; y <= hi[1]; ++y)
          for (long z = lo[2]; z <= hi[2]; ++z) entries_.push_back({cell_key(x, y, z), i});
    }
    const auto by_cell = [](const GridEntry& a, const GridEntry& b) {
      return a.cell != b.cell ? a.cell < b.cell : a.segment < b.segment;
    };
    std::sort(entries_.begin() + long(old), entries_.end(), by_cell);
    std::inplace_merge(entries_.begin(), entries_.begin() + long(old), entries_.end(), by_cell);
    entries_.erase(std::unique(entries_.begin(), entries_.end(),
                               [](const GridEntry& a, const GridEntry& b) { return a.cell == b.cell && a.segment == b.segment; }),
                   entries_.end());
  }

  // visit(i, j) once for every pair of segments of different strands, at least one on a strand
  // marked active, whose current boxes overlap (in the cell of the overlap's low corner only).
  template <class Visit>
  void for_each_candidate(const std::vector<Swept>& boxes, const std::vector<char>& active, Visit&& visit) const {
    for (size_t a = 0; a < entries_.size();) {
      size_t b = a;
      while (b < entries_.size() && entries_[b].cell == entries_[a].cell) ++b;
      for (size_t p = a; p < b; ++p) {
        const int i = entries_[p].segment;
        if (!active[size_t(i / m_)]) continue;
        for (size_t q = a; q < b; ++q) {
          const int j = entries_[q].segment;
          if (q == p || i / m_ == j / m_ || (active[size_t(j / m_)] && q < p)) continue;  // a pair of active ones once
          const Swept &bi = boxes[size_t(i)], &bj = boxes[size_t(j)];
          if ((bi.lo.array() > bj.hi.array()).any() || (bj.lo.array() > bi.hi.array()).any()) continue;
          const auto c = cell_of(bi.lo.cwiseMax(bj.lo));
          if (cell_key(c[0], c[1], c[2]) != entries_[a].cell) continue;
          visit(i, j);
        }
      }
      a = b;
    }
  }

 private:
  Eigen::Array<long, 3, 1> cell_of(const Vec3& x) const { return ((x - origin_) / h_).array().floor().cast<long>(); }
  int m_;
  double h_ = 0;
  Vec3 origin_;
  std::vector<GridEntry> entries_;
};

}  // namespace

CrossingStats prevent_crossings(HairState& s, const std::vector<Vec3>& start, const Eigen::Isometry3d& head_step,
                                double dt) {
  CrossingStats stats;
  const int m = s.masses_per_strand, strands = s.strands();
  if (strands < 2) return stats;
  std::vector<int> segments;
  for (int i = 0; i < int(s.x.size()); ++i)
    if (!s.is_root(size_t(i))) segments.push_back(i);
  std::vector<Swept> boxes(s.x.size());
  for (const int i : segments) boxes[size_t(i)] = swept_segment(s, start, size_t(i));
  SweepGrid grid(s, boxes, segments);
  std::vector<int> moved;  // the segments of the strands carried in the last round
  std::vector<char> active(size_t(strands), 1), carry(size_t(strands), 0);  // moved since tested; to carry
  // Each round tests the pairs of the strands moved since the last (all, first), and carries every
  // strand in a pair that meets. Two carried strands never meet (every point of both moves by one
  // affine map, invertible for a turn under 180 degrees), so each round that finds a pair carries at
  // least one more strand, and the rounds end.
  for (int round = 0; round <= strands; ++round) {
    for (const int i : moved) boxes[size_t(i)] = swept_segment(s, start, size_t(i));
    if (!moved.empty()) grid.add(boxes, moved);
    int contacts = 0, candidates = 0;
    std::fill(carry.begin(), carry.end(), 0);
    grid.for_each_candidate(boxes, active, [&](int i, int j) {
      ++candidates;
      if (apart_throughout(s, start, size_t(i), size_t(j))) return;
      const EdgeEdgeQuery q{{start[size_t(i - 1)], s.x[size_t(i - 1)]}, {start[size_t(i)], s.x[size_t(i)]},
                            {start[size_t(j - 1)], s.x[size_t(j - 1)]}, {start[size_t(j)], s.x[size_t(j)]}};
      if (!edge_edge_ccd(q).contact) return;
      ++contacts;
      carry[size_t(i / m)] = carry[size_t(j / m)] = 1;
    });
    stats.candidates += candidates;
    if (round == 0) stats.contacts = contacts;
    stats.rounds = round + 1, stats.left = contacts;
    if (contacts == 0) break;
    moved.clear();
    for (int k = 0; k < strands; ++k) {
      const size_t first = size_t(k * m + 1);
      active[size_t(k)] = carry[size_t(k)] && s.x[first] != head_step * start[first];
      if (!active[size_t(k)]) continue;
      ++stats.stopped;
      for (int i = k * m + 1; i < (k + 1) * m; ++i) {
        moved.push_back(i);
        const Vec3 carried = head_step * start[size_t(i)];
        s.v[size_t(i)] = (carried - start[size_t(i)]) / dt;
        s.x[size_t(i)] = carried;
      }
    }
  }
  return stats;
}

}  // namespace hairlod
