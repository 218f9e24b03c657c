#include "collision/point_scalp.h"

#include <gtest/gtest.h>

#include <random>

#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {

TriMesh synthetic_scalp() {
  const TriMesh head = make_synthetic_head();
  TriMesh scalp;
  scalp.vertices = head.vertices;
  for (size_t f = 0; f < head.faces.size(); ++f)
    if (head.face_part[f] == 1) scalp.faces.push_back(head.faces[f]);
  return scalp;
}

// Seeded points within 4 mm of the scalp, along the face normals.
std::vector<Eigen::Vector3d> near_scalp(const TriMesh& scalp, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> face(0, static_cast<int>(scalp.faces.size()) - 1);
  std::uniform_real_distribution<double> u(0, 1), offset(-0.004, 0.004);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const auto& t = scalp.faces[face(rng)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d &p0 = scalp.vertices[t[0]], &p1 = scalp.vertices[t[1]], &p2 = scalp.vertices[t[2]];
    const Eigen::Vector3d normal = (p1 - p0).cross(p2 - p0).normalized();
    out.push_back(p0 + a * (p1 - p0) + b * (p2 - p0) + offset(rng) * normal);
  }
  return out;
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
