// Grown strands whose roots lie inside the collision surface moved out onto
// it (sim/scene/lift_roots.h).
#include <gtest/gtest.h>

#include "sim/scene/lift_roots.h"

namespace hairlod {
namespace {

// A closed box, 10 cm a side about the origin, faces counter-clockwise seen from outside.
TriMesh box() {
  TriMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.push_back(0.05 * Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  m.faces = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
             {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

// Strands of three masses straight up along +Y from roots at the given heights under the box's top (y = 0.05).
HairState strands_up(const std::vector<double>& root_y) {
  HairState s;
  s.masses_per_strand = 3, s.rest_length_m = 0.003, s.mass_kg = 1e-5;
  for (size_t k = 0; k < root_y.size(); ++k) {
    const Eigen::Vector3d root(0.02 * double(k) - 0.02, root_y[k], 0);
    s.root_head.push_back(root), s.normal_head.push_back(Eigen::Vector3d::UnitY());
    for (int i = 0; i < 3; ++i) s.x.push_back(root + i * s.rest_length_m * Eigen::Vector3d::UnitY());
  }
  s.v.assign(s.x.size(), Eigen::Vector3d::Zero());
  return s;
}

TEST(LiftRoots, MovesAStrandWhoseRootIsDeeperThanTheSkinOutOntoTheSurfaceAndNoOther) {
  const TriMesh head = box();
  const ScalpContact surface(head, ScalpMethod::swept);
  // 4 mm inside (a coarse scalp's sag), 0.2 mm inside (within the skin), 1 mm outside.
  HairState s = strands_up({0.046, 0.0498, 0.051});
  const HairState before = s;
  const RootLift lift = lift_roots_onto(surface, s);
  EXPECT_EQ(lift.lifted, 1);
  EXPECT_NEAR(lift.max_m, 0.004, 1e-12);
  EXPECT_NEAR(s.root_head[0].y(), 0.05, 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR((s.x[size_t(i)] - before.x[size_t(i)]).y(), 0.004, 1e-12) << "mass " << i;
    EXPECT_EQ(s.x[size_t(3 + i)], before.x[size_t(3 + i)]);
    EXPECT_EQ(s.x[size_t(6 + i)], before.x[size_t(6 + i)]);
  }
  EXPECT_EQ(s.root_head[1], before.root_head[1]);
  EXPECT_EQ(s.root_head[2], before.root_head[2]);
}

// A root under the box's bottom face, its normal up into the box: the surface the search meets first
// (the bottom, from outside) faces down, against the root's normal, so it is not the root's surface.
TEST(LiftRoots, LeavesARootWhoseSurfaceAboveFacesAway) {
  const TriMesh head = box();
  const ScalpContact surface(head, ScalpMethod::swept);
  HairState s = strands_up({-0.06});
  const HairState before = s;
  EXPECT_EQ(lift_roots_onto(surface, s).lifted, 0);
  EXPECT_EQ(s.x, before.x);
}

}  // namespace
}  // namespace hairlod
