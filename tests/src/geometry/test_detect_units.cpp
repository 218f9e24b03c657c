#include "geometry/detect_units.h"

#include "geometry/cross_sections.h"

#include <gtest/gtest.h>

#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {
TriMesh scaled(TriMesh m, double s) {
  for (auto& v : m.vertices) v *= s;
  return m;
}
}  // namespace

TEST(DetectUnits, CrossSectionOfASphereIsItsChord) {
  SyntheticHeadParams p;  // a sphere: equal semi-axes, no neck, nose or ears
  p.cranium_semi_axes_m = Eigen::Vector3d::Constant(0.1);
  p.neck_radius_m = 0.001;
  p.neck_axis_z_m = 0;
  p.neck_bottom_y_m = -0.01;
  p.nose_height_m = p.ear_height_m = 0;
  const TriMesh sphere = make_synthetic_head(p);
  for (double d : {0.01, 0.05, 0.1, 0.15}) {
    const double chord = 2 * std::sqrt(d * (0.2 - d));
    EXPECT_NEAR(section_at(sphere, d).width(), chord, 0.01 * chord) << "depth " << d;
  }
  EXPECT_NEAR(estimate_head_breadth(sphere), 0.2, 0.002);
}

TEST(DetectUnits, SyntheticHeadIsFoundInEveryUnit) {
  SyntheticHeadParams p;
  p.subdivisions = 4;
  const TriMesh head = make_synthetic_head(p);
  for (LengthUnit u : kAllUnits) {
    const UnitGuess g = detect_units(scaled(head, 1.0 / metres_per_unit(u)));
    EXPECT_EQ(g.unit, u) << unit_name(u) << ": breadth " << g.head_breadth;
    // Breadth at ear level: the cranium's 15 cm plus the ears.
    EXPECT_GT(g.head_breadth_m, 0.15);
    EXPECT_LT(g.head_breadth_m, 0.15 + 2 * p.ear_height_m + 0.005);
  }
}

TEST(DetectUnits, TallNeckAndShouldersDoNotCount) {
  // A long neck (0.6 m) must not be read as head: the breadth stays at ear level.
  SyntheticHeadParams p;
  p.subdivisions = 4;
  p.neck_bottom_y_m = -0.6;
  p.neck_radius_m = 0.07;
  const UnitGuess g = detect_units(make_synthetic_head(p));
  EXPECT_EQ(g.unit, LengthUnit::m);
  EXPECT_LT(g.head_breadth_m, 0.19);
}
