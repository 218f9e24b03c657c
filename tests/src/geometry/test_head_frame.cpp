#include "geometry/head_frame.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

using namespace hairlod;

TEST(HeadFrame, ParsesSignedAxes) {
  EXPECT_EQ(parse_axis("+Y")->index, 1);
  EXPECT_EQ(parse_axis("-z")->sign, -1);
  EXPECT_EQ(parse_axis("-z")->index, 2);
  EXPECT_EQ(parse_axis("x")->sign, +1);
  EXPECT_FALSE(parse_axis(""));
  EXPECT_FALSE(parse_axis("+W"));
  EXPECT_FALSE(parse_axis("YY"));
  EXPECT_EQ(axis_name(*parse_axis("-y")), "-Y");
}

TEST(HeadFrame, EveryPerpendicularPairGivesARotationMappingUpToYAndFrontToZ) {
  int rotations = 0;
  for (int ui = 0; ui < 3; ++ui)
    for (int us : {-1, 1})
      for (int fi = 0; fi < 3; ++fi)
        for (int fs : {-1, 1}) {
          const HeadFrame frame{{ui, us}, {fi, fs}};
          const auto r = head_from_file(frame);
          if (ui == fi) {
            EXPECT_FALSE(r);
            continue;
          }
          ASSERT_TRUE(r);
          ++rotations;
          EXPECT_NEAR((*r * r->transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-15);
          EXPECT_NEAR(r->determinant(), 1.0, 1e-15);
          EXPECT_EQ(*r * frame.up.vector(), Eigen::Vector3d::UnitY());
          EXPECT_EQ(*r * frame.front.vector(), Eigen::Vector3d::UnitZ());
        }
  EXPECT_EQ(rotations, 24);  // the rotation group of the cube
}

TEST(HeadFrame, ZUpFileFromMaxMapsToYUp) {
  // 3ds Max: +Z up, the face looking down -Y.
  const auto r = head_from_file({{2, +1}, {1, -1}});
  ASSERT_TRUE(r);
  EXPECT_TRUE((*r * Eigen::Vector3d(0, 0, 1)).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE((*r * Eigen::Vector3d(0, -1, 0)).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE((*r * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 0, 0)));
}

TEST(HeadFrame, UnitsRoundTripByName) {
  for (LengthUnit u : kAllUnits) EXPECT_EQ(parse_unit(unit_name(u)), u);
  EXPECT_FALSE(parse_unit("furlong"));
  EXPECT_DOUBLE_EQ(metres_per_unit(LengthUnit::in), 0.0254);
  EXPECT_DOUBLE_EQ(metres_per_unit(LengthUnit::mm), 0.001);
}
