// Continuous collision (collision/ccd.h) against analytic answers: a vertex
// through a triangle and an edge across an edge at known times, turned and
// moved far from the origin; the minimum-separation variant against exact
// closest distances; and every query file of the public CCD benchmark part
// in ../shared/assets/ccd against its exact truth (no false negatives).
#include "collision/ccd.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "scalp_tools/ccd_queries.h"
#include "support/test_paths.h"

using namespace hairlod;

namespace {

MovingPoint still(const Eigen::Vector3d& x) { return {x, x}; }
MovingPoint moving(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return {a, b}; }

// Every point through one rigid motion (a turn and a shift).
void move_all(std::initializer_list<MovingPoint*> points, const Eigen::Isometry3d& m) {
  for (MovingPoint* p : points) p->t0 = m * p->t0, p->t1 = m * p->t1;
}

}  // namespace

// A vertex falling from y = 1 to y = -1 through the triangle in y = 0 meets it at t = 0.5; moved
// beside it, never; and its time of impact is at most 0.5 and within the tolerance-sized box of it.
TEST(Ccd, AVertexThroughATriangleMeetsItWhenItCrossesItsPlane) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), shift(-1000, 1000);
  for (int k = 0; k < 200; ++k) {
    const double x = 0.2 + 0.001 * k;  // inside for x + z < 1
    VertexFaceQuery hit{moving({x, 1, 0.3}, {x, -1, 0.3}), still({0, 0, 0}), still({1, 0, 0}), still({0, 0, 1})};
    VertexFaceQuery beside = hit;
    beside.p = moving({x + 0.6, 1, 0.3}, {x + 0.6, -1, 0.3});  // x + z > 1 by 0.1 at least
    const Eigen::Isometry3d m = Eigen::Translation3d(shift(rng), shift(rng), shift(rng)) *
                                Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(1, 2, 3).normalized());
    move_all({&hit.p, &hit.a, &hit.b, &hit.c, &beside.p, &beside.a, &beside.b, &beside.c}, m);
    const CcdResult r = vertex_face_ccd(hit);
    ASSERT_TRUE(r.contact) << k;
    EXPECT_LE(r.toi_s, 0.5);
    EXPECT_GT(r.toi_s, 0.5 - 1e-6);
    EXPECT_FALSE(vertex_face_ccd(beside).contact) << k;
  }
}

// Two edges crossing like an X when the moving one passes z = 0 at t = 0.25 (from z = 1 to z = -3).
TEST(Ccd, TwoEdgesMeetWhenOnePassesTheOther) {
  EdgeEdgeQuery q{still({-1, 0, 0}), still({1, 0, 0}), moving({0, -1, 1}, {0, -1, -3}), moving({0, 1, 1}, {0, 1, -3})};
  const CcdResult r = edge_edge_ccd(q);
  ASSERT_TRUE(r.contact);
  EXPECT_LE(r.toi_s, 0.25);
  EXPECT_GT(r.toi_s, 0.25 - 1e-6);
  q.a0 = still({0.5, 0, 0}), q.a1 = still({2, 0, 0});  // edge a now starts past x = 0.5: they pass 0.5 apart
  EXPECT_FALSE(edge_edge_ccd(q).contact);
}

// The coplanarity filter keeps motion that stays in one plane: a vertex sliding in the
// triangle's plane enters it where it crosses the edge x = 0 (t = 0.25), and an edge sliding
// along the other's line meets it end to end (t = 0.5); each beside its miss.
TEST(Ccd, MotionInOnePlaneIsNotFilteredOut) {
  VertexFaceQuery vf{moving({-0.5, 0, 0.2}, {1.5, 0, 0.2}), still({0, 0, 0}), still({1, 0, 0}), still({0, 0, 1})};
  CcdResult r = vertex_face_ccd(vf);
  ASSERT_TRUE(r.contact);
  EXPECT_LE(r.toi_s, 0.25);
  EXPECT_GT(r.toi_s, 0.25 - 1e-6);
  vf.p = moving({-0.5, 0, 1.2}, {1.5, 0, 1.2});  // beyond the corner at z = 1
  EXPECT_FALSE(vertex_face_ccd(vf).contact);
  EdgeEdgeQuery ee{still({0, 0, 0}), still({1, 0, 0}), moving({-2, 0, 0}, {0, 0, 0}), moving({-1.5, 0, 0}, {0.5, 0, 0})};
  r = edge_edge_ccd(ee);
  ASSERT_TRUE(r.contact);
  EXPECT_LE(r.toi_s, 0.75);  // b's end at -1.5 + 2t reaches 0 at t = 0.75
  EXPECT_GT(r.toi_s, 0.75 - 1e-6);
  ee.b0 = moving({-2, 1e-3, 0}, {0, 1e-3, 0}), ee.b1 = moving({-1.5, 1e-3, 0}, {0.5, 1e-3, 0});  // 1 mm aside, same plane
  EXPECT_FALSE(edge_edge_ccd(ee).contact);
}

// The minimum-separation variant: a vertex passing 0.01 above a triangle, and edges passing 0.01
// apart, against those exact closest distances. A separation over the gap is a contact; one under
// it by more than the stated false-positive factor (sqrt 3) is not.
TEST(Ccd, TheSeparationVariantAgreesWithTheExactClosestDistance) {
  const double gap = 0.01;
  const VertexFaceQuery vf{moving({0.2, gap, -1}, {0.2, gap, 2}), still({0, 0, 0}), still({1, 0, 0}), still({0, 0, 1})};
  // Edge b (along Y at x = 0) sweeps through z = 0 across edge a (along X): distance 0. Beside it,
  // edge a' along Y at x = gap: parallel to b, gap apart when b passes z = 0.
  const EdgeEdgeQuery ee{still({-1, 0, 0}), still({1, 0, 0}), moving({0, -1, 1}, {0, -1, -1}), moving({0, 1, 1}, {0, 1, -1})};
  const EdgeEdgeQuery ee_beside{still({gap, -1, 0}), still({gap, 1, 0}), moving({0, -1, 1}, {0, -1, -1}),
                                moving({0, 1, 1}, {0, 1, -1})};
  for (double s : {1.01 * gap, 2 * gap}) {
    EXPECT_TRUE(vertex_face_ccd(vf, {s}).contact) << s;
    EXPECT_TRUE(edge_edge_ccd(ee_beside, {s}).contact) << s;
  }
  for (double s : {0.0, 0.5 * gap, gap / std::sqrt(3.0) * 0.99}) {
    EXPECT_FALSE(vertex_face_ccd(vf, {s}).contact) << s;
    EXPECT_FALSE(edge_edge_ccd(ee_beside, {s}).contact) << s;
  }
  EXPECT_TRUE(edge_edge_ccd(ee).contact);
}

// The stated bound on false positives, where a corner's acceptance could break it: a vertex moving
// in a triangle's plane past its corner, and an edge's end past another's end, each a gap beyond
// sqrt(3) x the tolerance away at t = 0.5, turned and moved far from the origin. The motion stays
// in one plane (the coplanarity filter keeps every time) and a box's corner lands on the closest
// approach (t = 0.5, u = 1, v = 0), yet not within the tolerance on every axis, so no contact
// (with 10x the tolerance accepted at a corner, the vertex would be one). With a separation over
// the gap, each is one.
TEST(Ccd, ANearMissInOnePlaneBeyondTheToleranceIsNoContact) {
  const CcdParams p;
  const double gap = 2 * std::sqrt(3.0) * p.tolerance_m;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), shift(-10, 10);
  for (int k = 0; k < 50; ++k) {
    EdgeEdgeQuery ee{still({0, 0, 0}), still({1, 0, 0}), moving({1 + gap, -1, 0}, {1 + gap, 1, 0}),
                     moving({2 + gap, 0, 0}, {2 + gap, 2, 0})};
    VertexFaceQuery vf{moving({1 + gap, 0, -1}, {1 + gap, 0, 1}), still({0, 0, 0}), still({1, 0, 0}), still({0, 0, 1})};
    const Eigen::Isometry3d m = Eigen::Translation3d(shift(rng), shift(rng), shift(rng)) *
                                Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(3, -1, 2).normalized());
    move_all({&ee.a0, &ee.a1, &ee.b0, &ee.b1, &vf.p, &vf.a, &vf.b, &vf.c}, m);
    EXPECT_FALSE(edge_edge_ccd(ee, p).contact) << k;
    EXPECT_FALSE(vertex_face_ccd(vf, p).contact) << k;
    CcdParams skin = p;
    skin.separation_m = 1.01 * gap;
    EXPECT_TRUE(edge_edge_ccd(ee, skin).contact) << k;
    EXPECT_TRUE(vertex_face_ccd(vf, skin).contact) << k;
  }
}

// The benchmark part's every file: no false negatives against the exact truth.
// (The false positives and the speed are the study's: results/ccd/.)
TEST(Ccd, NoContactOfTheBenchmarkIsMissed) {
  const auto dir = test::shared_assets() / "ccd";
  ASSERT_TRUE(test::have(dir));
  long queries = 0, positives = 0;
  for (const CcdQueryFile& f : read_ccd_query_folder(dir)) {
    for (size_t i = 0; i < f.size(); ++i) {
      const CcdResult r =
          f.kind == CcdKind::vertex_face ? vertex_face_ccd(f.vertex_face[i]) : edge_edge_ccd(f.edge_edge[i]);
      if (f.truth[i]) {
        EXPECT_TRUE(r.contact) << f.path << " query " << i;
      }
      ++queries, positives += f.truth[i];
    }
  }
  EXPECT_EQ(queries, 804 + 875);
  EXPECT_GT(positives, 100);
}
