#include "collision/point_scalp.h"

#include <gtest/gtest.h>

#include <random>

#include "support/scalps.h"
#include "synth/synthetic_head.h"

using namespace hairlod;
using test::near_scalp;

namespace {

TriMesh synthetic_scalp() {
  const TriMesh head = make_synthetic_head();
  TriMesh scalp;
  scalp.vertices = head.vertices;
  for (size_t f = 0; f < head.faces.size(); ++f)
    if (head.face_part[f] == 1) scalp.faces.push_back(head.faces[f]);
  return scalp;
}

}  // namespace

TEST(PointScalp, ShellAnswersAnalyticOffsets) {
  TriMesh tri;
  tri.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.faces = {{0, 1, 2}};  // outward normal +Z
  for (PointScalpMethod m : {PointScalpMethod::exhaustive, PointScalpMethod::binary_search, PointScalpMethod::bvh}) {
    const PointScalpCollider c(tri, ShellParams{0.002, 0.0}, m);
    const PointHit inside = c.query({0.2, 0.2, -0.001});
    EXPECT_TRUE(inside.hit) << method_name(m);
    EXPECT_NEAR(inside.depth, 0.001, 1e-15);
    EXPECT_EQ(inside.closest, Eigen::Vector3d(0.2, 0.2, 0));
    EXPECT_EQ(inside.normal, Eigen::Vector3d(0, 0, 1));
    EXPECT_TRUE(c.query({0.2, 0.2, 0}).hit) << "touching counts";
    EXPECT_FALSE(c.query({0.2, 0.2, 0.0001}).hit) << "in front";
    EXPECT_FALSE(c.query({0.2, 0.2, -0.0021}).hit) << "behind the shell";
    EXPECT_FALSE(c.query({0.6, 0.6, -0.001}).hit) << "outside the edge planes";
    EXPECT_TRUE(c.query({0.5, 0.5, -0.001}).hit) << "on the hypotenuse";
  }
}

TEST(PointScalp, BvhAgreesWithTheExhaustiveTestExactly) {
  const TriMesh scalp = synthetic_scalp();
  const PointScalpCollider all(scalp, {}, PointScalpMethod::exhaustive);
  const PointScalpCollider bvh(scalp, {}, PointScalpMethod::bvh);
  int hits = 0;
  for (const auto& p : near_scalp(scalp, 3000, 1)) {
    const PointHit a = all.query(p), b = bvh.query(p);
    ASSERT_EQ(a.hit, b.hit) << p.transpose();
    ASSERT_EQ(a.face, b.face);
    hits += a.hit;
  }
  EXPECT_GT(hits, 600);  // offsets are uniform in +-4 mm and the shell is 2 mm deep: about a quarter
}

TEST(PointScalp, PaperBinarySearchNeverInventsAHitAndItsMissesAreMeasured) {
  const TriMesh scalp = synthetic_scalp();
  const PointScalpCollider all(scalp, {}, PointScalpMethod::exhaustive);
  const PointScalpCollider paper(scalp, {}, PointScalpMethod::binary_search);
  int hits = 0, missed = 0;
  for (const auto& p : near_scalp(scalp, 3000, 2)) {
    const PointHit a = all.query(p), b = paper.query(p);
    if (b.hit) {
      ASSERT_TRUE(a.hit) << p.transpose();
    }
    hits += a.hit;
    missed += a.hit && !b.hit;
  }
  std::printf("paper binary search: missed %d of %d hits (%.1f%%)\n", missed, hits, 100.0 * missed / hits);
  EXPECT_GT(missed, 0);  // one branch per level: masses near a split plane fall on the wrong side
  EXPECT_LT(missed, hits);
}

TEST(PointScalp, PointsOnSharedEdgesAndVerticesAlwaysHit) {
  // In exact arithmetic a point on an edge or a vertex the scalp shares
  // between faces is in their shells (s = 0, on the edge planes). Rounding
  // must not open a crack there: every such point hits, with 0 in front, at
  // the origin and 10 km away.
  for (double offset : {0.0, 1e4}) {
    TriMesh scalp = synthetic_scalp();
    for (auto& v : scalp.vertices) v.array() += offset;
    std::vector<int> faces_at(scalp.vertices.size(), 0);
    for (const auto& f : scalp.faces)
      for (int k = 0; k < 3; ++k) ++faces_at[f[k]];
    const PointScalpCollider collider(scalp, {0.002, 0.0}, PointScalpMethod::exhaustive);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    int tested = 0, missed = 0;
    for (const auto& f : scalp.faces)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d &a = scalp.vertices[f[k]], &b = scalp.vertices[f[(k + 1) % 3]];
        if (faces_at[f[k]] < 5 || faces_at[f[(k + 1) % 3]] < 5) continue;  // away from the scalp's border
        for (const Eigen::Vector3d& p : {a, Eigen::Vector3d(a + u(rng) * (b - a))}) {
          ++tested;
          if (!collider.query(p).hit) ++missed;
        }
      }
    std::printf("offset %g m: %d points on interior edges and vertices, %d missed\n", offset, tested, missed);
    EXPECT_GT(tested, 1000);
    EXPECT_EQ(missed, 0);
  }
}
