// Every plausibility gate trips on a head made wrong in the way it guards
// against, and none trips on the heads we have (test_preprocess_heads.cpp).
#include "scalp_tools/plausibility.h"

#include <gtest/gtest.h>

#include "support/test_paths.h"

using namespace hairlod;

namespace {

PreprocessResult synthetic(const HairlineParams& hairline, double edge_m = RemeshParams{}.target_edge_m) {
  PreprocessRequest req;
  req.import.path = test::synthetic_head_obj();
  req.hairline = hairline;
  req.remesh.target_edge_m = edge_m;
  req.roots.count = 500;
  return preprocess(req);
}

// The gates of r whose measure starts with `measure`, and whether any failed.
bool trips(const PreprocessResult& r, const std::string& measure) {
  bool found = false, failed = false;
  for (const Gate& g : r.gates)
    if (g.measure.rfind(measure, 0) == 0) {
      found = true;
      if (!g.pass) {
        failed = true;
        std::printf("trips: %s\n", g.message().c_str());
      }
    }
  EXPECT_TRUE(found) << "no gate named " << measure;
  return failed;
}

}  // namespace

TEST(Plausibility, TheSyntheticHeadPassesEveryGate) {
  for (const Gate& g : synthetic({}).gates) EXPECT_TRUE(g.pass) << g.message();
}

// The bangs head in its file's axes (pitched 13 deg from its automatic
// frame) and its flat CT nose: the brow once passed for the nose tip.
TEST(Plausibility, TheBangsHeadInItsStatedAxesPassesEveryGate) {
  ASSERT_TRUE(test::have(test::bangs_head()));
  PreprocessRequest req;
  req.import.path = test::bangs_head();
  req.import.frame_source = FrameSource::axes;
  req.import.frame = {{0, +1}, {1, -1}};  // +X up, -Y front
  req.roots.count = 500;
  for (const Gate& g : preprocess(req).gates) EXPECT_TRUE(g.pass) << g.message();
}

TEST(Plausibility, AHairlineDownOverTheFacePutsTheNoseAndEyesOnTheScalp) {
  HairlineParams h;
  h.front_depth = 1.1;  // the synthetic nose tip is 0.84 S below the crown
  const PreprocessResult r = synthetic(h);
  EXPECT_TRUE(trips(r, "nose tip"));
  EXPECT_TRUE(trips(r, "left eye"));
  EXPECT_TRUE(trips(r, "right eye"));
}

TEST(Plausibility, AHairlineDownOverTheEarsPutsThemOnTheScalp) {
  HairlineParams h;
  h.ear_clearance = -0.4;  // the hairline 0.4 S below the ears' tops (0.67 S): over them
  const PreprocessResult r = synthetic(h);
  EXPECT_TRUE(trips(r, "left ear"));
  EXPECT_TRUE(trips(r, "right ear"));
}

TEST(Plausibility, ATinyCapIsNoScalp) {
  HairlineParams h;
  h.front_depth = h.back_depth = 0.15;
  EXPECT_TRUE(trips(synthetic(h), "scalp area"));
}

TEST(Plausibility, AScalpOverTheWholeHeadIsTooLargeAShare) {
  HairlineParams h;
  h.front_depth = h.back_depth = 1.75;
  h.ear_clearance = -2;  // no notch over the ears
  EXPECT_TRUE(trips(synthetic(h), "scalp share"));
}

TEST(Plausibility, AScalpRunningDownTheNeckDropsTooFarBelowTheEars) {
  HairlineParams h;
  h.back_depth = 1.9;  // the nape at 1.25 S is human; 1.9 S is the base of the neck
  EXPECT_TRUE(trips(synthetic(h), "scalp's lowest point"));
}

TEST(Plausibility, ARemeshThatStraysFromTheHeadIsRefusedUnlessAskedCoarse) {
  PreprocessResult r = synthetic({});
  EXPECT_FALSE(trips(r, "Hausdorff"));
  r.remeshed.hausdorff_m = 3e-3;  // a remesher gone wrong at the default edge (3.5 mm: limit 2.1 mm)
  r.gates = check_plausibility(r);
  EXPECT_TRUE(trips(r, "Hausdorff"));
  // The paper's coarse scalp strays by about its edge, and is what was asked for.
  EXPECT_FALSE(trips(synthetic({}, 0.034), "Hausdorff"));
}
