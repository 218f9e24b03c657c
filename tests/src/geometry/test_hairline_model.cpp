// The hairline's notch over the ears (hairline_model.h): where an ear was
// found, absent or unclear.
#include "geometry/hairline_model.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairlod;

namespace {
const double kDeg = 3.14159265358979323846 / 180;
}  // namespace

TEST(HairlineModel, TheNotchLiftsTheHairlineOverAFoundEarOnlyAndNoneOverAnAbsentOne) {
  const HairlineParams h;
  Ear found;
  found.finding = Ear::found;
  found.span = {85 * kDeg, 100 * kDeg, 0.7};
  Ear absent;
  absent.finding = Ear::absent;
  const Ear unclear;
  // Over the ear: clear of its top by the clearance.
  EXPECT_NEAR(hairline_depth(h, found, 92 * kDeg), 0.7 - h.ear_clearance, 1e-12);
  EXPECT_NEAR(hairline_depth(h, found, -92 * kDeg), 0.7 - h.ear_clearance, 1e-12);
  // Within the margin still flat; far from the ear, the plain hairline.
  EXPECT_NEAR(hairline_depth(h, found, 85 * kDeg - 0.9 * h.ear_margin_rad), 0.7 - h.ear_clearance, 1e-12);
  EXPECT_NEAR(hairline_depth(h, found, 0), h.front_depth, 1e-9);
  EXPECT_NEAR(hairline_depth(h, found, 180 * kDeg), h.back_depth, 1e-9);
  // No ear: no notch; unclear: the typical ear's.
  const double plain = h.back_depth + (h.front_depth - h.back_depth) * std::pow(0.5 * (1 + std::cos(92 * kDeg)), h.shape_exponent);
  EXPECT_NEAR(hairline_depth(h, absent, 92 * kDeg), plain, 1e-12);
  EXPECT_NEAR(hairline_depth(h, unclear, 92 * kDeg), h.typical_ear.top_depth - h.ear_clearance, 1e-12);
  // The notch only ever lifts the hairline.
  for (double a = -180; a <= 180; a += 1)
    for (const Ear* e : {static_cast<const Ear*>(&found), &unclear}) EXPECT_LE(hairline_depth(h, *e, a * kDeg), hairline_depth(h, absent, a * kDeg) + 1e-12);
}
