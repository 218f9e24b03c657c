// A real groom as referee of the hairline: the bangs groom's roots (CT2Hair
// capture, its own head) must lie on the scalp preprocess finds on that head
// with no flags. Roots sit at the front hairline, where a hairline model is
// most likely wrong.
#include <gtest/gtest.h>

#include <limits>

#include "geometry/closest_on_triangle.h"
#include "geometry/hairline_model.h"
#include "io/read_hair.h"
#include "scalp_tools/preprocess.h"
#include "support/test_paths.h"

using namespace hairlod;

namespace {

struct RootCount {
  int near_head = 0, on_scalp = 0;
};

// Roots within 3 mm of the head surface, and those of them on the scalp: no
// farther from the scalp than from the head, beyond the remeshing's Hausdorff
// distance and half a millimetre.
RootCount count_roots(const PreprocessResult& r, const HairStrands& groom) {
  const ImportReport& rep = r.imported.report;
  const double scale = metres_per_unit(rep.units), slack = r.remeshed.hausdorff_m + 0.5e-3;
  RootCount c;
  for (size_t s = 0; s < groom.size(); ++s) {
    const Eigen::Vector3d p = scale * (rep.frame.rotation * groom.root(s));
    const double to_head = distance_to_mesh(r.imported.mesh, p);
    if (to_head > 3e-3) continue;
    ++c.near_head;
    const double to_scalp = distance_to_mesh(r.remeshed.mesh, p);
    c.on_scalp += to_scalp <= to_head + slack;
    if (to_scalp > to_head + slack)  // where the hairline model misses: depth below the crown, azimuth, margin
      std::printf("  off the scalp: depth %.3f S, azimuth %.0f deg, hairline margin %.3f S, %.1f mm from the scalp\n",
                  (r.landmarks.crown.y() - p.y()) / r.landmarks.cap_breadth_m,
                  std::atan2(p.x() - r.landmarks.crown.x(), p.z() - r.landmarks.crown.z()) * 180 / 3.14159265358979,
                  hairline_margin(HairlineParams{}, r.landmarks, p), to_scalp * 1e3);
  }
  return c;
}

}  // namespace

TEST(GroomHairline, BangsRootsLieOnTheScalpFoundWithNoFlags) {
  ASSERT_TRUE(test::have(test::bangs_head()));
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const HairStrands groom = read_hair(test::bangs_groom());
  ASSERT_EQ(groom.size(), 100u);
  ASSERT_EQ(groom.points.size(), 1165u);

  PreprocessRequest automatic;
  automatic.import.path = test::bangs_head();
  const RootCount a = count_roots(preprocess(automatic), groom);

  PreprocessRequest flags = automatic;  // the README's axes: --up +X --front -Y
  flags.import.frame_source = FrameSource::axes;
  flags.import.frame = {{0, +1}, {1, -1}};
  const RootCount f = count_roots(preprocess(flags), groom);
  std::printf("bangs roots within 3 mm of the head on the scalp: automatic %d of %d (%.1f%%), "
              "--up +X --front -Y %d of %d (%.1f%%)\n",
              a.on_scalp, a.near_head, 100.0 * a.on_scalp / a.near_head, f.on_scalp, f.near_head,
              100.0 * f.on_scalp / f.near_head);
  // The automatic frame and unit bring the groom onto its head as the stated axes do.
  ASSERT_GE(a.near_head, 50);
  EXPECT_NEAR(a.near_head, f.near_head, 2);
}

// The target (issue 13): 98 % of those roots on the scalp. The
// hairline model used to miss it (85.7 %): its temples sat too high and its
// fixed ear notch cut hair where this earless CT head has some. Now the
// temples run down to the sideburns (shape exponent 2) and a notch sits only
// over an ear found on the head (none here).
TEST(GroomHairline, BangsRootsNearTheHeadAreNinetyEightPercentOnTheScalp) {
  ASSERT_TRUE(test::have(test::bangs_head()));
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const HairStrands groom = read_hair(test::bangs_groom());
  PreprocessRequest automatic;
  automatic.import.path = test::bangs_head();
  const PreprocessResult r = preprocess(automatic);
  EXPECT_EQ(r.landmarks.ear[0].finding, Ear::absent);
  EXPECT_EQ(r.landmarks.ear[1].finding, Ear::absent);
  const RootCount a = count_roots(r, groom);
  EXPECT_GE(a.on_scalp, 0.98 * a.near_head) << a.on_scalp << " of " << a.near_head;
}
