// The approximate point-scalp colliders (rough rectangles, signed distance
// grid) against the exact per-triangle shell test: exact where their model
// is exact (a flat patch), and their measured error on the synthetic head's
// remeshed scalp (about 18k triangles of 3.5 mm).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include "collision/point_scalp.h"
#include "collision/rough_rectangles.h"
#include "collision/sdf_grid.h"
#include "core/error.h"
#include "scalp_tools/preprocess.h"
#include "support/scalps.h"

using namespace hairlod;
using test::flat_patch;
using test::near_scalp;

namespace {

// The scalp's boundary: edges with one face.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boundary_edges(const TriMesh& m) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) ++count[std::minmax(f[k], f[(k + 1) % 3])];
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  for (const auto& [e, n] : count)
    if (n == 1) out.emplace_back(m.vertices[e.first], m.vertices[e.second]);
  return out;
}

double distance_to_boundary(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& edges,
                            const Eigen::Vector3d& p) {
  double best = 1e300;
  for (const auto& [a, b] : edges) {
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

struct Errors {
  int hits = 0, false_positives = 0, false_negatives = 0;
  int near_boundary = 0;  // errors within 5 mm of the scalp's boundary
  int total() const { return false_positives + false_negatives; }
};

template <class Collider>
Errors errors_against(const Collider& approx, const PointScalpCollider& exact, const std::vector<Eigen::Vector3d>& pts,
                      const TriMesh& scalp) {
  static const auto edges = boundary_edges(scalp);
  Errors e;
  for (const auto& p : pts) {
    const bool a = approx.query(p).hit, x = exact.query(p).hit;
    e.hits += x;
    e.false_positives += a && !x;
    e.false_negatives += !a && x;
    if (a != x) e.near_boundary += distance_to_boundary(edges, p) < 0.005;
  }
  return e;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// ---------------------------------------------------------------------------
// Rough bounding rectangles

TEST(RoughRectangles, RejectsFewerThanOneFacePerRectangle) {
  EXPECT_THROW(RoughRectangleCollider(flat_patch(1, 2), {}, {0}), Error);
  EXPECT_THROW(RoughRectangleCollider(flat_patch(1, 2), {}, {-3}), Error);
}

TEST(RoughRectangles, ExactOnAFlatPatchAwayFromTheBoundary) {
  // 10 cm of 5 mm squares: the rectangles all lie in the patch's plane, so
  // over the patch the shell answer is the exact one; only beyond its
  // boundary can a rectangle (bounding a group's corners along its principal
  // axes) reach out, by at most its own size.
  const TriMesh patch = flat_patch(0.1, 20);
  const ShellParams shell;
  const PointScalpCollider exact(patch, shell, PointScalpMethod::exhaustive);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(0, 0.1), z(-0.004, 0.004), beyond(0.03, 0.05);
  for (int fpr : {1, 4, 16, 64}) {
    const RoughRectangleCollider rough(patch, shell, {fpr});
    int hits = 0, same_face = 0, outside_hits = 0;
    double farthest_face = 0;
    for (int i = 0; i < 4000; ++i) {
      const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
      const PointHit a = rough.query(p), x = exact.query(p);
      ASSERT_EQ(a.hit, x.hit) << "faces_per_rectangle " << fpr << " at " << p.transpose();
      // Beyond the patch by more than a rectangle's size: always a miss.
      outside_hits += rough.query({-beyond(rng), 0.1 + beyond(rng), p.z()}).hit;
      if (!x.hit) continue;
      ++hits;
      EXPECT_NEAR(a.depth, x.depth, 1e-15);
      EXPECT_LT((a.closest - x.closest).norm(), 1e-15);
      EXPECT_LT((a.normal - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
      // The face: of the winning rectangle's group. Rectangles overlap their
      // neighbours (ties between coplanar rectangles go to the lower one), so
      // it is not always the face holding p; with one face per rectangle it
      // is the face whose own rectangle holds p: within sqrt(2) of its longest
      // edge (7.1 mm) of its centroid.
      const auto& f = patch.faces[a.face];
      const Eigen::Vector3d centroid = (patch.vertices[f[0]] + patch.vertices[f[1]] + patch.vertices[f[2]]) / 3.0;
      const double d = (centroid - a.closest).norm();
      if (fpr == 1) {
        EXPECT_LT(d, std::sqrt(2.0) * (0.005 * std::sqrt(2.0)));  // sqrt(2) x the longest edge
      }
      farthest_face = std::max(farthest_face, d);
      same_face += a.face == x.face;
    }
    std::printf(
        "rough rectangles on a flat patch, %d faces per rectangle: %d rectangles, %d of 4000 hits, all agree; "
        "face = the exact test's in %d, farthest reported face centroid %.1f mm\n",
        fpr, rough.rectangles(), hits, same_face, farthest_face * 1e3);
    EXPECT_GT(hits, 800);  // a quarter: the shell is 2 of the 8 mm of offsets
    EXPECT_EQ(outside_hits, 0);
  }
}

TEST(RoughRectangles, ErrorAgainstTheExactTestOnTheSyntheticScalp) {
  const TriMesh& scalp = test::remeshed_synthetic_scalp();
  const ShellParams shell;
  const PointScalpCollider exact(scalp, shell, PointScalpMethod::bvh);
  const std::vector<Eigen::Vector3d> pts = near_scalp(scalp, 20000, 11);
  std::vector<Errors> found;
  for (int fpr : {1, 4, 16, 64}) {
    const RoughRectangleCollider rough(scalp, shell, {fpr});
    const Errors e = errors_against(rough, exact, pts, scalp);
    std::printf(
        "rough rectangles, %d faces per rectangle (%d rectangles of %zu faces): FP %d, FN %d of %d exact "
        "hits in %zu points within 4 mm (%d errors within 5 mm of the scalp's boundary)\n",
        fpr, rough.rectangles(), scalp.faces.size(), e.false_positives, e.false_negatives, e.hits, pts.size(),
        e.near_boundary);
    found.push_back(e);
    // The reported face is one of the rectangle's group: with one face per
    // rectangle, the hit point is in that face's own plane shell.
    if (fpr != 1) continue;
    for (const auto& p : pts) {
      const PointHit h = rough.query(p);
      if (!h.hit) continue;
      const auto& f = scalp.faces[h.face];
      const Eigen::Vector3d &a = scalp.vertices[f[0]], &b = scalp.vertices[f[1]], &c = scalp.vertices[f[2]];
      const double s = (b - a).cross(c - a).normalized().dot(p - a);
      ASSERT_GE(s, -shell.thickness_m - 1e-12);
      ASSERT_LE(s, shell.tolerance_m + 1e-12);
    }
  }
  // Coarser groups bend away from the curved scalp (a 64-face group spans
  // ~3 cm, its chord's sagitta on the ~9 cm radius cap is ~1 mm): the error
  // must not fall as the groups grow.
  for (size_t i = 1; i < found.size(); ++i) EXPECT_LE(found[i - 1].total(), found[i].total());
  EXPECT_LT(found.front().total(), found.back().total());
}

// ---------------------------------------------------------------------------
// Signed distance grid

TEST(SdfGrid, RejectsANonPositiveCell) {
  const TriMesh patch = flat_patch(0.01, 2);
  EXPECT_THROW(SdfGridCollider(patch, {}, {0.0}), Error);
  EXPECT_THROW(SdfGridCollider(patch, {}, {-0.001}), Error);
  EXPECT_THROW(SdfGridCollider(patch, {}, {std::nan("")}), Error);
  EXPECT_THROW(SdfGridCollider(patch, {}, {1e-9}), Error) << "over 2^31 grid points";
}

TEST(SdfGrid, InterpolatesTheLinearFieldOfAFlatPatchExactly) {
  // Over the patch's interior the signed distance is z, linear, which
  // trilinear interpolation reproduces; distances are stored as float, so
  // "exactly" is to 1e-9 m (float's 6e-8 of a 4 mm distance).
  const TriMesh patch = flat_patch(0.05, 10);
  const ShellParams shell;
  const double h = 0.001;
  const SdfGridCollider sdf(patch, shell, {h});
  const PointScalpCollider exact(patch, shell, PointScalpMethod::exhaustive);
  std::printf("sdf grid on a 5 cm flat patch, 1 mm cells: %lld grid points, %lld in the band\n", sdf.grid_points(),
              sdf.band_points());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(2 * h, 0.05 - 2 * h), z(-0.004, 0.004), beyond(2 * h, 0.005);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
    const PointHit a = sdf.query(p);
    const bool near_shell_plane = std::abs(p.z()) < 1e-9 || std::abs(p.z() + shell.thickness_m) < 1e-9;
    if (!near_shell_plane) {
      ASSERT_EQ(a.hit, exact.query(p).hit) << p.transpose();
    }
    if (!a.hit) continue;
    ++hits;
    ASSERT_NEAR(a.depth, -p.z(), 1e-9) << p.transpose();
    EXPECT_EQ(a.normal, Eigen::Vector3d(0, 0, 1));
    EXPECT_LT((a.closest - Eigen::Vector3d(p.x(), p.y(), 0)).norm(), 1e-9);
    // The nearest corner's face: within a cell diagonal of p's foot.
    const auto& f = patch.faces[a.face];
    const Eigen::Vector3d centroid = (patch.vertices[f[0]] + patch.vertices[f[1]] + patch.vertices[f[2]]) / 3.0;
    EXPECT_LT((centroid - a.closest).norm(), 0.005 + std::sqrt(3.0) * h);
    // Beyond the boundary the nearest point is on it: not over the scalp.
    EXPECT_FALSE(sdf.query({-beyond(rng), p.y(), p.z()}).hit);
    EXPECT_FALSE(sdf.query({p.x(), 0.05 + beyond(rng), p.z()}).hit);
  }
  EXPECT_GT(hits, 4000);
}

TEST(SdfGrid, ErrorFallsWithTheCellOnTheSyntheticScalp) {
  const TriMesh& scalp = test::remeshed_synthetic_scalp();
  const ShellParams shell;
  const PointScalpCollider exact(scalp, shell, PointScalpMethod::bvh);
  const std::vector<Eigen::Vector3d> pts = near_scalp(scalp, 20000, 12);
  std::vector<Errors> found;
  for (double cell_mm : {2.0, 1.0, 0.5}) {
    const auto t0 = std::chrono::steady_clock::now();
    const SdfGridCollider sdf(scalp, shell, {cell_mm * 1e-3});
    const double build_s = seconds_since(t0);
    const Errors e = errors_against(sdf, exact, pts, scalp);
    std::printf(
        "sdf grid, %.1f mm cells: built in %.2f s, %lld grid points, %lld in the band; FP %d, FN %d of %d "
        "exact hits in %zu points within 4 mm (%d errors within 5 mm of the scalp's boundary)\n",
        cell_mm, build_s, sdf.grid_points(), sdf.band_points(), e.false_positives, e.false_negatives, e.hits,
        pts.size(), e.near_boundary);
    found.push_back(e);
  }
  for (size_t i = 1; i < found.size(); ++i) EXPECT_LT(found[i].total(), found[i - 1].total());
}
