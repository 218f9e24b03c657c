#include "collision/hair_broad_phase.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/parallel_for.h"

namespace hairlod {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kEps = std::numeric_limits<double>::epsilon();

void validate(const StrandSet& set, double tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Error("close_pairs: tolerance must be positive and finite, got " + std::to_string(tolerance));
  if (set.masses_per_strand <= 0)
    throw Error("close_pairs: masses_per_strand must be positive, got " + std::to_string(set.masses_per_strand));
  if (set.positions.size() % size_t(set.masses_per_strand) != 0)
    throw Error("close_pairs: " + std::to_string(set.positions.size()) + " positions are not a whole number of " +
                std::to_string(set.masses_per_strand) + "-mass strands");
  for (const Vec3& p : set.positions)
    if (!p.allFinite()) throw Error("close_pairs: a mass position is not finite");
}

// The one predicate of all three methods, on the input coordinates (the
// difference of two close coordinates is exact, so 10 km from the origin
// changes nothing): touching counts.
struct Close {
  const std::vector<Vec3>& p;
  double tol2;
  long long tests = 0;
  bool operator()(int i, int j) {
    ++tests;
    return (p[i] - p[j]).squaredNorm() <= tol2;
  }
};

// The pruning (boxes, cells) must never drop a pair the predicate accepts,
// so that the three methods return the same list. When the predicate holds,
// each coordinate of p_i - p_j is at most tol (1 + 4 eps) in exact
// arithmetic (the rounded squares and sum lose 3 eps, the difference one).
// A pruning bound computed in floating point moves by a few eps times the
// magnitude of what it is computed from; `slack` is added to the tolerance
// to cover that, 16 eps of the magnitude (a tiny fraction of the tolerance).
double slack(double magnitude, double tol) { return 16 * kEps * (magnitude + tol); }

// The paper's O(N^3): each mass against every mass of every later strand.
void exhaustive(const StrandSet& set, Close& close, std::vector<ClosePair>& out) {
  const int n = int(set.positions.size()), m = set.masses_per_strand;
  for (int i = 0; i < n; ++i)
    for (int j = (i / m + 1) * m; j < n; ++j)
      if (close(i, j)) out.push_back({i, j});
}

// The paper's strand boxes: mass i meets the masses of a later strand only
// when it lies in that strand's box (min/max of its masses grown by the
// tolerance). A close pair passes: p_j is in the box, p_i within tol of p_j.
// The boxes are in the input coordinates: growing max by tol rounds by eps
// |max|, hence the slack of the largest coordinate (4e-11 m at 10 km).
void strand_boxes(const StrandSet& set, double tol, Close& close, std::vector<ClosePair>& out,
                  long long& box_tests) {
  const int n = int(set.positions.size()), m = set.masses_per_strand, strands = set.strands();
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<Vec3> lo(strands, Vec3::Constant(inf)), hi(strands, Vec3::Constant(-inf));
  double magnitude = 0;
  for (int k = 0; k < n; ++k) {
    lo[k / m] = lo[k / m].cwiseMin(set.positions[k]);
    hi[k / m] = hi[k / m].cwiseMax(set.positions[k]);
    magnitude = std::max(magnitude, set.positions[k].cwiseAbs().maxCoeff());
  }
  const double grow = tol + slack(magnitude, tol);
  for (int s = 0; s < strands; ++s) {
    lo[s].array() -= grow;
    hi[s].array() += grow;
  }
  for (int i = 0; i < n; ++i) {
    const Vec3& p = set.positions[i];
    for (int s = i / m + 1; s < strands; ++s) {
      ++box_tests;
      if ((p.array() < lo[s].array()).any() || (p.array() > hi[s].array()).any()) continue;
      for (int j = s * m; j < (s + 1) * m; ++j)
        if (close(i, j)) out.push_back({i, j});
    }
  }
}

struct Entry {
  std::uint64_t key;  // grid cell
  int mass, strand;
};

// LSD radix sort by key(x), 11 bits a pass (keys < 2^bits); stable. Two
// passes for grids of up to 2^22 cells (160^3); 8000 masses take 22 us
// against 360 us for std::sort on this machine. The close pairs are sorted
// by (i, j) the same way (std::sort took 6 % of a held demo run's samples,
// a quarter of its broad phase; perf, one thread).
template <class T, class Key>
void radix_sort(std::vector<T>& e, std::vector<T>& tmp, int bits, Key key) {
  constexpr int kDigit = 11, kBuckets = 1 << kDigit;
  tmp.resize(e.size());
  for (int shift = 0; shift < bits; shift += kDigit) {
    const auto digit = [&](const T& x) { return size_t((key(x) >> shift) & (kBuckets - 1)); };
    size_t start[kBuckets + 1] = {};
    for (const T& x : e) ++start[digit(x) + 1];
    for (int b = 0; b < kBuckets; ++b) start[b + 1] += start[b];
    for (const T& x : e) tmp[start[digit(x)]++] = x;
    e.swap(tmp);
  }
}

struct Rows {
  std::uint64_t start[5], len[5];  // each forward row's first key relative to the cell's, and its length
};

// The cells whose entries are E[begin, end) (whole cells) against themselves
// and their forward rows; E[n] is a sentinel key above every cell.
void sweep(const Entry* E, int n, int begin_at, int end_at, const Rows& rows, Close& close,
           std::vector<ClosePair>& out) {
  if (begin_at >= end_at) return;
  const auto test = [&](const Entry& a, const Entry& b) {
    if (a.strand != b.strand && close(a.mass, b.mass))
      out.push_back({std::min(a.mass, b.mass), std::max(a.mass, b.mass)});
  };
  const auto key_less = [](const Entry& x, std::uint64_t k) { return x.key < k; };
  int cursor[5];
  for (int r = 0; r < 5; ++r)
    cursor[r] = int(std::lower_bound(E, E + n, E[begin_at].key + rows.start[r], key_less) - E);
  for (int begin = begin_at, end = begin_at; begin < end_at; begin = end) {
    const std::uint64_t key = E[begin].key;
    while (E[end].key == key) ++end;
    for (int u = begin; u < end; ++u)
      for (int v = u + 1; v < end; ++v) test(E[u], E[v]);
    for (int r = 0; r < 5; ++r) {
      const std::uint64_t first = key + rows.start[r], last = first + rows.len[r] - 1;
      // A cursor usually moves by 0, 1 or 2 entries: two branch-free steps,
      // then a loop that is rarely entered.
      int c = cursor[r];
      c += int(E[c].key < first);
      c += int(E[c].key < first);
      while (E[c].key < first) ++c;
      cursor[r] = c;
      for (; E[c].key <= last; ++c)
        for (int u = begin; u < end; ++u) test(E[u], E[c]);
    }
  }
}

// Uniform grid as sorted cell keys. Integer cell coordinates are taken from
// the set's min corner, x = floor((p - min) / h), so they stay small and
// exact 10 km from the origin; the rounding of p - min and of the division
// is a few eps of the set's extent, and cells of h = tol + slack(extent)
// keep every close pair in the same or adjacent cells. Coordinates are padded
// by one cell on each side, so a neighbour's key is the cell's key plus a
// constant: key = (x NY + y) NZ + z. Masses are sorted by key; the three
// cells (x + dx, y + dy, z - 1 .. z + 1) of a neighbour row are one
// contiguous key range, and as the cells are visited in key order each row's
// start only moves forward (one cursor per row: a merge, no lookups). Half
// the 27-stencil meets each pair of cells once: the cell itself, (0, 0, +1)
// and the rows (0, +1), (+1, -1), (+1, 0), (+1, +1).
void uniform_grid(const StrandSet& set, double tol, Close& close, std::vector<ClosePair>& out, int threads) {
  const int n = int(set.positions.size()), m = set.masses_per_strand;
  if (n == 0) return;
  Vec3 lo = set.positions[0], hi = lo;
  for (const Vec3& p : set.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double extent = (hi - lo).maxCoeff();
  // At most 2^20 cells per axis, so keys fit in 64 bits; bigger cells are
  // still conservative, only slower.
  const double h = std::max(tol + slack(extent, tol), extent * 0x1p-20), inv_h = 1 / h;
  const auto cell = [&](double x) { return std::uint64_t(x * inv_h) + 1; };  // x >= 0: truncation is floor
  const std::uint64_t ny = cell(extent) + 2, nz = ny;  // cells 1 .. cell(extent), padded
  // Scratch reused across calls: allocating and first touching ~256 KB per
  // call costs more than the whole search (page faults when the heap trims).
  thread_local std::vector<Entry> e, tmp;
  e.resize(n);
  std::uint64_t max_key = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 q = set.positions[k] - lo;
    e[k] = {(cell(q.x()) * ny + cell(q.y())) * nz + cell(q.z()), k, k / m};
    max_key = std::max(max_key, e[k].key);
  }
  radix_sort(e, tmp, std::bit_width(max_key), [](const Entry& x) { return x.key; });

  e.push_back({~std::uint64_t(0), 0, 0});  // sentinel: every scan stops at n
  // First key of each forward row, relative to the cell's key, and its length.
  const Rows rows{{1, nz - 1, (ny - 1) * nz - 1, ny * nz - 1, (ny + 1) * nz - 1}, {1, 3, 3, 3, 3}};
  // Runs of whole cells, a few per thread (their costs differ with the
  // density), each swept with its own cursors.
  const int chunks = threads > 1 && n >= 2048 ? 4 * threads : 1;
  std::vector<int> cut(size_t(chunks) + 1, n);
  cut[0] = 0;
  for (int c = 1; c < chunks; ++c) {
    int k = std::max(cut[size_t(c) - 1], int((long long)n * c / chunks));
    while (k > 0 && k < n && e[size_t(k)].key == e[size_t(k) - 1].key) ++k;
    cut[size_t(c)] = k;
  }
  const Entry* const E = e.data();  // e is thread_local: the workers must not name it
  if (chunks == 1) {
    sweep(E, n, 0, n, rows, close, out);
  } else {
    std::vector<std::vector<ClosePair>> parts(static_cast<size_t>(chunks));
    std::vector<long long> tests(static_cast<size_t>(chunks), 0);
    parallel_for(threads, chunks, [&](int c) {
      Close local{close.p, close.tol2};
      sweep(E, n, cut[size_t(c)], cut[size_t(c) + 1], rows, local, parts[size_t(c)]);
      tests[size_t(c)] = local.tests;
    });
    for (int c = 0; c < chunks; ++c) {
      out.insert(out.end(), parts[size_t(c)].begin(), parts[size_t(c)].end());
      close.tests += tests[size_t(c)];
    }
  }
  // In (i, j) order, as std::sort would leave them: the key i 2^b + j, j < 2^b.
  const int b = std::bit_width(unsigned(n));
  thread_local std::vector<ClosePair> pair_tmp;
  radix_sort(out, pair_tmp, 2 * b, [b](const ClosePair& p) { return std::uint64_t(p.i) << b | std::uint64_t(p.j); });
}

}  // namespace

const char* broad_phase_name(BroadPhase b) {
  switch (b) {
    case BroadPhase::exhaustive: return "paper_exhaustive";
    case BroadPhase::strand_boxes: return "paper_strand_boxes";
    case BroadPhase::uniform_grid: return "uniform_grid";
  }
  return "?";
}

std::vector<ClosePair> close_pairs(const StrandSet& strands, double tolerance_m, BroadPhase method,
                                   BroadPhaseStats* stats, int threads) {
  validate(strands, tolerance_m);
  Close close{strands.positions, tolerance_m * tolerance_m};
  long long box_tests = 0;
  std::vector<ClosePair> out;
  out.reserve(strands.positions.size());
  switch (method) {
    case BroadPhase::exhaustive: exhaustive(strands, close, out); break;
    case BroadPhase::strand_boxes: strand_boxes(strands, tolerance_m, close, out, box_tests); break;
    case BroadPhase::uniform_grid: uniform_grid(strands, tolerance_m, close, out, threads); break;
  }
  if (stats) *stats = {close.tests, box_tests};
  return out;
}

}  // namespace hairlod
