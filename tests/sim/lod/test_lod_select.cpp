// Level choice: the switching points of a sweep out and back (hysteresis),
// no flicker for a camera jittering on a threshold, and the projected width
// against its closed form.
#include "sim/lod/lod_select.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace hairlod;

namespace {

// Where the level changes along a sweep of the measure, starting at `start`.
struct Switch {
  double at;
  HairLevel to;
};
template <class F>
std::vector<Switch> sweep(double from, double to, double step, HairLevel start, F choose) {
  std::vector<Switch> out;
  HairLevel l = start;
  for (double m = from; step > 0 ? m <= to : m >= to; m += step) {
    const HairLevel next = choose(m, l);
    if (next != l) out.push_back({m, next});
    l = next;
  }
  return out;
}

}  // namespace

TEST(LodSelect, DistanceSweepSwitchesOncePerThresholdWithHysteresis) {
  const LevelThresholds t;  // 1.5 m and 4 m, 10 %
  const auto choose = [&](double d, HairLevel l) { return level_by_distance(d, l, t); };
  const auto out = sweep(0.5, 6.0, 0.001, HairLevel::strands, choose);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].at, 1.65, 0.0011);
  EXPECT_EQ(out[0].to, HairLevel::clusters);
  EXPECT_NEAR(out[1].at, 4.4, 0.0011);
  EXPECT_EQ(out[1].to, HairLevel::strips);
  const auto back = sweep(6.0, 0.5, -0.001, HairLevel::strips, choose);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[0].at, 3.6, 0.0011);
  EXPECT_EQ(back[0].to, HairLevel::clusters);
  EXPECT_NEAR(back[1].at, 1.35, 0.0011);
  EXPECT_EQ(back[1].to, HairLevel::strands);
}

TEST(LodSelect, CameraJitteringOnAThresholdDoesNotFlicker) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);  // 5 %, inside the 10 % band
  for (const double threshold : {1.5, 4.0})
    for (const HairLevel start : {HairLevel::strands, HairLevel::clusters, HairLevel::strips}) {
      HairLevel l = level_by_distance(threshold, start);
      int changes = 0;
      for (int frame = 0; frame < 1000; ++frame) {
        const HairLevel next = level_by_distance(threshold * (1 + jitter(rng)), l);
        changes += next != l;
        l = next;
      }
      EXPECT_EQ(changes, 0) << "threshold " << threshold << " from " << hair_level_name(start);
    }
  // Without hysteresis the same camera flickers: the test can tell.
  LevelThresholds none;
  none.hysteresis = 0;
  HairLevel l = HairLevel::strands;
  int changes = 0;
  for (int frame = 0; frame < 1000; ++frame) {
    const HairLevel next = level_by_distance(1.5 * (1 + jitter(rng)), l, none);
    changes += next != l;
    l = next;
  }
  EXPECT_GT(changes, 100);
}

TEST(LodSelect, ProjectedWidthAndLevelByWidth) {
  EXPECT_NEAR(projected_width_px(1.0, 1.0, M_PI / 2, 1000), 500.0, 1e-9);  // tan 45 = 1
  EXPECT_NEAR(projected_width_px(0.01, 2.0, M_PI / 3, 1080), 0.01 * 1080 / (4 * std::tan(M_PI / 6)), 1e-9);
  const LevelThresholds t;  // 24 px and 4 px, 10 %
  const auto choose = [&](double px, HairLevel l) { return level_by_width(px, l, t); };
  const auto shrinking = sweep(100, 1, -0.01, HairLevel::strands, choose);
  ASSERT_EQ(shrinking.size(), 2u);
  EXPECT_EQ(shrinking[0].to, HairLevel::clusters);
  EXPECT_NEAR(shrinking[0].at, 24 / 1.1, 0.011);  // 1 / px past (1 / 24) * 1.1
  EXPECT_EQ(shrinking[1].to, HairLevel::strips);
  EXPECT_NEAR(shrinking[1].at, 4 / 1.1, 0.011);
}
