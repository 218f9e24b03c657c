// Masses against a moving scalp (sim/physics/scalp_contact.h), on a flat
// square scalp in the head frame's y = 0 plane facing +Y, where every answer
// is known: where a path crosses it, which way is out, what the responses
// leave.
#include "sim/physics/scalp_contact.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "collision/surface_crossings.h"
#include "strands.h"

using namespace hairlod;

namespace {

TriMesh square() {
  TriMesh m;
  m.vertices = {{-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};  // counter-clockwise seen from +Y: outward normal +Y
  return m;
}

// The head moved 1 m along +X and turned 90 deg about +Z: the head's +Y is the world's -X.
const Eigen::Isometry3d kPose = Eigen::Translation3d(1, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());

HairState two_masses(const Eigen::Vector3d& root, const Eigen::Vector3d& tip) {
  return test::one_strand({root, tip}, (tip - root).norm(), 1e-5);
}

}  // namespace

TEST(ScalpContact, ASweptPathThroughTheScalpIsCaughtWhereItCrossesInTheWorldFrame) {
  const ScalpContact scalp(square(), ScalpMethod::swept);
  const ScalpContact::StepPoses poses(kPose, kPose);
  // Head frame (0.2, 0.01, 0.3) -> (0.2, -0.01, 0.3): crosses y = 0 at (0.2, 0, 0.3).
  const Eigen::Vector3d x0 = kPose * Eigen::Vector3d(0.2, 0.01, 0.3), x1 = kPose * Eigen::Vector3d(0.2, -0.01, 0.3);
  Eigen::Vector3d surface, normal;
  ASSERT_TRUE(scalp.reached(poses, x0, x1, surface, normal));
  EXPECT_LT((surface - kPose * Eigen::Vector3d(0.2, 0, 0.3)).norm(), 1e-12);
  EXPECT_LT((normal - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);  // the head's +Y in the world
  // A path that stays outside, or passes beside the square, is not.
  EXPECT_FALSE(scalp.reached(poses, x0, kPose * Eigen::Vector3d(0.2, 0.001, 0.3), surface, normal));
  EXPECT_FALSE(scalp.reached(poses, kPose * Eigen::Vector3d(1.5, 0.01, 0), kPose * Eigen::Vector3d(1.5, -0.01, 0),
                             surface, normal));
}

TEST(ScalpContact, ADiscreteMethodSeesAMassInsideTheShellOnly) {
  ShellParams shell;  // 2 mm behind the surface, 0.1 mm in front
  for (ScalpMethod m : {ScalpMethod::paper_exhaustive, ScalpMethod::bvh}) {
    const ScalpContact scalp(square(), m, shell);
    const Eigen::Isometry3d head_from_world = kPose.inverse();
    EXPECT_TRUE(scalp.touching(head_from_world, kPose * Eigen::Vector3d(0.1, -0.001, 0.1)));
    EXPECT_FALSE(scalp.touching(head_from_world, kPose * Eigen::Vector3d(0.1, -0.005, 0.1)));  // through the shell
    EXPECT_FALSE(scalp.touching(head_from_world, kPose * Eigen::Vector3d(0.1, 0.001, 0.1)));
  }
}

TEST(ScalpContact, ProjectionPutsTheMassBackOutsideAndKeepsCoulombsBound) {
  const ScalpContact scalp(square(), ScalpMethod::swept);
  HairPhysics p;
  p.coulomb_mu = 0.3;
  // Identity pose: a tip that moved from 1 cm above the scalp to 1 cm below it.
  HairState s = two_masses(Eigen::Vector3d(0, 0.05, 0), Eigen::Vector3d(0.2, -0.01, 0.3));
  const std::vector<Eigen::Vector3d> x_prev = {s.x[0], Eigen::Vector3d(0.2, 0.01, 0.3)};
  s.v[1] = Eigen::Vector3d(2, -1.2, 0);  // inward 1.2 m/s, sliding 2 m/s
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  EXPECT_EQ(project_out_of_scalp(s, x_prev, p, scalp, I, I), 1);
  EXPECT_NEAR(s.x[1].y(), kSkin_m, 1e-12);  // back on the surface plus the skin
  EXPECT_NEAR(s.x[1].x(), 0.2, 1e-12);
  EXPECT_NEAR(s.v[1].y(), 0, 1e-12);          // inward normal velocity removed
  EXPECT_NEAR(s.v[1].x(), 2 - 0.3 * 1.2, 1e-12);  // tangential reduced by mu |dv_n|
  EXPECT_EQ(s.x[0], Eigen::Vector3d(0, 0.05, 0));  // the root is not the response's
}

TEST(ScalpContact, ThePapersResponseZeroesTheVelocityAndAddsItsForces) {
  const ScalpContact scalp(square(), ScalpMethod::bvh);
  HairPhysics p;
  p.scalp_friction_n_s_per_m = 1e-4, p.scalp_absorption_n_s_per_m = 2e-4, p.scalp_repulsion_n_s_per_m = 5e-4;
  HairState s = two_masses(Eigen::Vector3d(0, 0.05, 0), Eigen::Vector3d(0.1, -0.001, 0.1));
  s.v[1] = Eigen::Vector3d(0.5, -1, 0);
  std::vector<Eigen::Vector3d> f(2, Eigen::Vector3d::Zero());
  EXPECT_EQ(paper_scalp_response(s, p, scalp, Eigen::Isometry3d::Identity(), f), 1);
  EXPECT_EQ(s.v[1], Eigen::Vector3d::Zero());
  // (friction + absorption - repulsion) * v_before = -2e-4 * (0.5, -1, 0).
  EXPECT_LT((f[1] - (-2e-4) * Eigen::Vector3d(0.5, -1, 0)).norm(), 1e-15);
  EXPECT_EQ(f[0], Eigen::Vector3d::Zero());
}

// A mass whose segment from its parent went through the scalp turns about
// the parent onto the contact plane, lifted by the skin: its distance to
// the parent stays the rest length exactly. Pushed out along the normal
// (the response before), the segment stretched.
TEST(ScalpContact, KeptOutsideAtLengthTheSegmentKeepsItsRestLength) {
  const ScalpContact scalp(square(), ScalpMethod::swept);
  const ScalpContact::StepPoses still(Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  const Eigen::Vector3d parent(0, 0.004, 0);
  const double length = 0.01;
  const Eigen::Vector3d through = parent + length * Eigen::Vector3d(0.6, -0.8, 0);  // 4 mm below the scalp
  Eigen::Vector3d x = through;
  EXPECT_EQ(keep_outside_at_length(scalp, still, parent, length, x), 1);
  EXPECT_NEAR((x - parent).norm(), length, 1e-15);
  EXPECT_NEAR(x.y(), kSkin_m, 1e-15);
  EXPECT_GT(x.x(), through.x());  // turned on, not pulled back
  // Along the normal instead: the same mass ends 0.5 mm above the scalp, 30 % short of its rest length.
  Eigen::Vector3d pushed = through;
  ASSERT_TRUE(push_out_of_scalp(scalp, still, HairPhysics{}, parent, pushed, nullptr, true));
  EXPECT_GT(std::abs((pushed - parent).norm() / length - 1), 0.25);
  // A segment that meets no scalp is left alone.
  Eigen::Vector3d free = parent + length * Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d was = free;
  EXPECT_EQ(keep_outside_at_length(scalp, still, parent, length, free), 0);
  EXPECT_EQ(free, was);
}

// A narrow crease (a V slot along Z, walls 11 deg off the vertical, open upwards), a parent 3 mm
// above its bottom, 0.4 mm from a wall, and segments of 5 mm aimed all round, most into a wall:
// kept outside, every segment ends clear of both walls (the exact crossing count of
// collision/surface_crossings.h is 0) and at rest length. Turning onto one wall's plane puts the
// mass behind the other; the fallback used to move it out along one wall's normal without looking,
// into the other wall.
TEST(ScalpContact, KeptOutsideInACreaseEverySegmentEndsClearAtItsRestLength) {
  TriMesh v;
  v.vertices = {{-0.004, 0.02, -0.02}, {-0.004, 0.02, 0.02}, {0, 0, 0.02}, {0, 0, -0.02}, {0.004, 0.02, 0.02}, {0.004, 0.02, -0.02}};
  v.faces = {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}, {3, 4, 5}};  // normals up into the valley
  const ScalpContact scalp(v, ScalpMethod::swept);
  const SurfaceCrossings referee(v);
  const ScalpContact::StepPoses still(Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  const Eigen::Vector3d parent(0.0002, 0.003, 0);
  const double length = 0.005;
  int into_wall = 0, kept = 0;
  for (int k = 0; k < 400; ++k) {
    const double polar = M_PI * (k % 20 + 0.5) / 20, azimuth = 2 * M_PI * (k / 20 + 0.37) / 20;
    Eigen::Vector3d x = parent + length * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                                                          std::sin(polar) * std::sin(azimuth));
    into_wall += referee.crossings(parent, x) != 0;
    const int r = keep_outside_at_length(scalp, still, parent, length, x);
    ASSERT_EQ(referee.crossings(parent, x), 0) << k;
    kept += r < 2 && std::abs((x - parent).norm() - length) < 1e-12;
  }
  EXPECT_GT(into_wall, 100);
  EXPECT_EQ(kept, 400);
}

// A root on a remeshed scalp lies a chord's sag inside the head surface (here 0.1 mm under the
// square), and a segment tested from it to a mass inside meets nothing. Tested from the root
// lifted by the skin along its normal (segment_start), the mass is found and turned out.
TEST(ScalpContact, TheFirstSegmentIsTestedFromTheRootLiftedOutOfASagInside) {
  const ScalpContact scalp(square(), ScalpMethod::swept);
  const ScalpContact::StepPoses still(Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  const double length = 0.003;
  HairState s = two_masses({0, -0.0001, 0}, Eigen::Vector3d(0.002, -0.0001, 0) + Eigen::Vector3d(0, -0.0022, 0));
  s.rest_length_m = length;
  Eigen::Vector3d from_root = s.x[1];
  EXPECT_EQ(keep_outside_at_length(scalp, still, s.x[0], length, from_root), 0);
  EXPECT_LT(from_root.y(), 0);  // left inside
  const Eigen::Vector3d start = segment_start(s, Eigen::Isometry3d::Identity(), 1);
  EXPECT_NEAR(start.y(), kSkin_m - 0.0001, 1e-15);
  Eigen::Vector3d lifted = s.x[1];
  EXPECT_EQ(keep_outside_at_length(scalp, still, s.x[0], length, lifted, &start), 1);
  EXPECT_GE(lifted.y(), kSkin_m - 1e-12);
  EXPECT_NEAR((lifted - s.x[0]).norm(), length, 1e-12);
}

// A parent just past the square's edge (0.2 mm) and 0.1 mm under its plane, as hair that came in
// from below an open scalp sits at its boundary, and segments from it up through the square within a
// skin of the parent. The point short of the crossing is then the parent itself, a direction of no
// length; the fallback took it (it is clear: past the edge), putting the mass at its parent, a
// segment of length 0, and answered 1, "kept at length". Now it takes a direction at rest length
// that meets nothing.
TEST(ScalpContact, AParentAtTheScalpsEdgeDoesNotCollapseItsSegment) {
  const ScalpContact scalp(square(), ScalpMethod::swept);
  const ScalpContact::StepPoses still(Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  const Eigen::Vector3d parent(1.0002, -0.0001, 0);
  const double length = 0.003;
  for (const Eigen::Vector3d& aim : {Eigen::Vector3d(-0.95, 0.31, 0), Eigen::Vector3d(-0.9, 0.3, 0.3),
                                     Eigen::Vector3d(-0.9, 0.35, -0.2)}) {
    Eigen::Vector3d x = parent + length * aim.normalized(), surface, normal;
    ASSERT_TRUE(scalp.reached(still, parent, x, surface, normal));
    ASSERT_LT((surface - parent).norm(), kSkin_m);
    EXPECT_EQ(keep_outside_at_length(scalp, still, parent, length, x), 1) << aim.transpose();
    EXPECT_FALSE(scalp.reached(still, parent, x, surface, normal)) << aim.transpose();
    EXPECT_NEAR((x - parent).norm(), length, 1e-12) << aim.transpose();
  }
}
