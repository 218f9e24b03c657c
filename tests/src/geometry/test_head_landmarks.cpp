// Ears as the hairline sees them (head_landmarks.h: find_ears), on the
// synthetic head whose ears are known bumps, without them, and turned into
// a head whose sides narrow below the cap.
#include "geometry/head_landmarks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {

const double kDeg = 3.14159265358979323846 / 180;

HeadLandmarks found_on(const TriMesh& m) {
  const auto cap = cap_section(m);
  EXPECT_TRUE(cap.has_value());
  return head_landmarks(m, *cap);
}

}  // namespace

TEST(HeadLandmarks, TheSyntheticEarsAreFoundWhereTheirBumpsAre) {
  const SyntheticHeadParams p;
  const HeadLandmarks l = found_on(make_synthetic_head(p));
  // The bumps point 92.9 deg from the front (direction (+-1, -0.12, -0.05)), 0.14 rad wide.
  for (int side = 0; side < 2; ++side) {
    const Ear& e = l.ear[side];
    ASSERT_EQ(e.finding, Ear::found) << "side " << side;
    const double middle = 0.5 * (e.span.azimuth_min_rad + e.span.azimuth_max_rad) / kDeg;
    EXPECT_NEAR(middle, 92.9, 3.0);
    EXPECT_LT(e.span.azimuth_min_rad, 85 * kDeg);
    EXPECT_GT(e.span.azimuth_max_rad, 100 * kDeg);
    EXPECT_GT(e.span.top_depth, 0.55);
    EXPECT_LT(e.span.top_depth, 0.8);
    EXPECT_EQ(e.tip.x() > 0, side == 0);
  }
  // The analytic landmarks agree with the mesh's.
  const HeadLandmarks exact = synthetic_head_landmarks(p);
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(exact.ear[side].finding, Ear::found);
    EXPECT_NEAR(exact.ear[side].span.top_depth, l.ear[side].span.top_depth, 0.02);
    EXPECT_NEAR(exact.ear[side].span.azimuth_min_rad, l.ear[side].span.azimuth_min_rad, 2 * kDeg);
    EXPECT_NEAR(exact.ear[side].span.azimuth_max_rad, l.ear[side].span.azimuth_max_rad, 2 * kDeg);
  }
}

TEST(HeadLandmarks, WithoutEarsASideThatWidensBelowTheCapIsUnclearAndOneThatNarrowsHasNoEar) {
  SyntheticHeadParams p;
  p.ear_height_m = 0;
  // The ellipsoid skull is widest 0.75 S down, wider than its cap: an ear
  // might lie flat against it, so the typical ear's notch is kept.
  HeadLandmarks l = found_on(make_synthetic_head(p));
  EXPECT_EQ(l.ear[0].finding, Ear::unclear);
  EXPECT_EQ(l.ear[1].finding, Ear::unclear);
  // Squeezed below the cap, the sides narrow: nothing stands out, no ear.
  TriMesh m = make_synthetic_head(p);
  const double crown = synthetic_head_landmarks(p).crown.y(), s = synthetic_head_landmarks(p).cap_breadth_m;
  for (auto& v : m.vertices) {
    const double t = (crown - v.y()) / s;
    if (t > 0.45) v.x() *= std::max(0.6, 1 - 0.5 * (t - 0.45));
  }
  l = found_on(m);
  EXPECT_EQ(l.ear[0].finding, Ear::absent);
  EXPECT_EQ(l.ear[1].finding, Ear::absent);
}
