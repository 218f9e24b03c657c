// A whole scene run on the synthetic head's package: a violent shake with
// continuous scalp collision leaves no mass inside the head under the scalp
// (the analytic head is the referee), and the same scene twice gives
// bit-identical frames.
#include "sim/scene/run_scene.h"

#include <gtest/gtest.h>

#include "support/packages.h"
#include "support/test_paths.h"
#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {

const std::filesystem::path& synthetic_package() {
  static const std::filesystem::path dir = [] {
    PreprocessRequest req;
    req.import.path = test::synthetic_head_obj();
    req.import.frame_source = FrameSource::axes;  // the analytic surface is the referee, in the head's own frame
    req.roots.count = 5000;
    return test::written_package("run_scene", req);
  }();
  return dir;
}

Scene violent_shake() {
  Scene sc;
  sc.package = synthetic_package();
  sc.hair.strands = 200;
  sc.motion.preset = MotionPreset::shake;
  sc.motion.amplitude_deg = 60, sc.motion.frequency_hz = 3;  // peak 11 rad/s: the crown moves at 1.2 m/s
  sc.time.substeps = 2, sc.time.duration_s = 1.5;
  sc.integrator = Integrator::ftl;
  sc.contact = ContactResponse::projection;
  sc.collision.scalp = ScalpMethod::swept;
  sc.collision.hair = HairCollision::uniform_grid;
  return sc;
}

}  // namespace

TEST(RunScene, ViolentShakeLeavesNoMassInsideTheHeadUnderTheScalp) {
  ASSERT_TRUE(test::have(test::synthetic_head_obj()));
  const Scene sc = violent_shake();
  const Package package = read_package(sc.package);
  RunSummary r;
  const std::vector<RunFrame> kept = run_scene_frames(sc, package, &r);
  const SyntheticHeadParams head;
  const HeadLandmarks landmarks = synthetic_head_landmarks(head);
  // The package is in the synthetic head's own frame (the referee's).
  for (const auto& v : package.head.vertices) ASSERT_LT(std::abs(synthetic_head_radial_gap(head, v)), 1e-6);
  long long checked = 0, inside = 0;
  double deepest = 0;
  for (const RunFrame& f : kept)
    for (size_t i = 0; i < f.positions.size(); ++i) {
      if (i % size_t(r.masses_per_strand) == 0) continue;  // roots sit on the scalp
      const Eigen::Vector3d p = f.pose.inverse() * f.positions[i].cast<double>();
      const Eigen::Vector3d on_surface = synthetic_head_radius(head, p.normalized()) * p.normalized();
      if (!synthetic_head_in_scalp(head, landmarks, on_surface)) continue;
      ++checked;
      // Inside by more than the mesh's chord sag (3.5 mm edges on a 10 cm head: < 0.02 mm) and float rounding.
      const double gap = synthetic_head_radial_gap(head, p);
      if (gap < -1e-4) ++inside;
      deepest = std::min(deepest, gap);
    }
  std::printf("%d frames, %lld masses over the scalp checked, %lld inside (deepest %.3f mm)\n", int(kept.size()),
              checked, inside, deepest * 1e3);
  EXPECT_GT(checked, 100000);
  EXPECT_EQ(inside, 0);
  EXPECT_FALSE(r.blow_up) << r.blow_up->message();
  // The run's own accuracy report agrees (its referee: ray parity on the package's head), and the
  // strands keep their rest length against the head.
  EXPECT_EQ(r.accuracy.max_beneath, 0);
  EXPECT_LT(r.accuracy.max_stretch, 1e-9);
  for (const RunFrame& f : kept) ASSERT_EQ(f.accuracy.beneath, 0) << "frame " << f.index;
}

// The share of pairs left, with and without the root pairs (in both sums at every frame): the demo's
// refind_64 figures (results/accuracy/README.md), none found, and only root pairs found.
TEST(RunScene, SharesOfPairsLeftTakeTheRootPairsOutOfBothSums) {
  RunSummary r;
  r.frames = 90;
  r.accuracy.pairs_under_tolerance = 828, r.accuracy.close_pairs_found = 384665;
  r.accuracy.root_pairs.under_tolerance = 8;
  EXPECT_DOUBLE_EQ(pairs_left_share(r, false), 828.0 / 384665.0);
  EXPECT_DOUBLE_EQ(pairs_left_share(r, true), 108.0 / 383945.0);
  r.accuracy.pairs_under_tolerance = r.accuracy.close_pairs_found = 720;
  EXPECT_DOUBLE_EQ(pairs_left_share(r, false), 1.0);
  EXPECT_EQ(pairs_left_share(r, true), 0.0);
  r.accuracy = {};
  EXPECT_EQ(pairs_left_share(r, false), 0.0);
  EXPECT_EQ(pairs_left_share(r, true), 0.0);
}

TEST(RunScene, SameSceneGivesBitIdenticalFramesOnAnyNumberOfThreads) {
  ASSERT_TRUE(test::have(test::synthetic_head_obj()));
  Scene sc = violent_shake();
  sc.time.duration_s = 0.3;
  sc.threads = 1;
  const Package package = read_package(sc.package);
  const std::vector<RunFrame> a = run_scene_frames(sc, package), b = run_scene_frames(sc, package);
  sc.threads = 2;
  const std::vector<RunFrame> two = run_scene_frames(sc, package);
  sc.threads = 5;  // more threads than this machine's cores
  const std::vector<RunFrame> five = run_scene_frames(sc, package);
  for (const std::vector<RunFrame>* r : {&b, &two, &five}) {
    ASSERT_EQ(a.size(), r->size());
    long long contacts = 0;
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].positions, (*r)[k].positions) << "frame " << k;
      EXPECT_EQ(a[k].scalp_contacts, (*r)[k].scalp_contacts) << "frame " << k;
      EXPECT_EQ(a[k].hair_pairs, (*r)[k].hair_pairs) << "frame " << k;
      contacts += a[k].scalp_contacts;
    }
    EXPECT_GT(contacts, 0) << "the scene must touch the head";
  }
}
