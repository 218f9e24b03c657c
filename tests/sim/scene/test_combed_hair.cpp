// The default scene (assets/scenes/demo_shake.json, what `make demo` runs)
// grows a combed hairstyle that leaves the face clear: no mass of any strand
// in front of the eyes, in the head's frame, at any frame of its shake. The
// paper's drape on the same head does hang hair there (the veil the issue
// shows), so the test can tell the two apart. The eyes are the synthetic
// head's (3.2 cm either side, 1.5 cm above the cranium's centre, on its
// surface); "in front" is a 20-degree cone forward from each, widened by 12 mm.
#include <gtest/gtest.h>

#include <cmath>

#include "support/packages.h"
#include "sim/scene/run_scene.h"
#include "support/test_paths.h"
#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {

const std::filesystem::path& synthetic_package() {
  static const std::filesystem::path dir = [] {
    PreprocessRequest req;
    req.import.path = test::synthetic_head_obj();
    req.import.frame_source = FrameSource::axes;  // the head's own frame, where its eyes are known
    return test::written_package("combed", req);
  }();
  return dir;
}

std::vector<Eigen::Vector3d> synthetic_eyes() {
  std::vector<Eigen::Vector3d> eyes;
  for (const double side : {1.0, -1.0}) {
    const Eigen::Vector3d d = Eigen::Vector3d(side * 0.032, 0.015, 0.09).normalized();
    eyes.push_back(synthetic_head_radius(SyntheticHeadParams{}, d) * d);
  }
  return eyes;
}

// Masses in front of the eyes over the run, the head's frame.
int masses_in_front_of_the_eyes(const std::vector<RunFrame>& frames) {
  const std::vector<Eigen::Vector3d> eyes = synthetic_eyes();
  const double slope = std::tan(20 * M_PI / 180);
  int count = 0;
  for (const RunFrame& f : frames) {
    const Eigen::Isometry3d head_from_world = f.pose.inverse();
    for (const auto& p : f.positions) {
      const Eigen::Vector3d q = head_from_world * p.cast<double>();
      for (const auto& e : eyes) {
        const Eigen::Vector3d v = q - e;
        count += v.z() > 0 && v.head<2>().norm() < slope * v.z() + 0.012;
      }
    }
  }
  return count;
}

}  // namespace

TEST(CombedHair, TheDefaultSceneLeavesTheFaceClearAndTheDrapeDoesNot) {
  ASSERT_TRUE(test::have(test::synthetic_head_obj()));
  const std::filesystem::path file = std::filesystem::path(HAIRLOD_SOURCE_DIR) / "assets/scenes/demo_shake.json";
  Scene sc = read_scene(file);
  ASSERT_EQ(sc.hair.style, HairStyle::combed);
  sc.package = synthetic_package();
  sc.outputs = {};
  const Package package = read_package(sc.package);
  RunSummary r;
  const std::vector<RunFrame> frames = run_scene_frames(sc, package, &r);
  ASSERT_FALSE(r.blow_up) << r.blow_up->message();
  ASSERT_EQ(frames.size(), size_t(scene_frames(sc) + 1));
  const int combed = masses_in_front_of_the_eyes(frames);
  // The same hair draped as in the paper's scenes, on the still head.
  sc.hair.style = HairStyle::drape;
  sc.motion.preset = MotionPreset::none;
  sc.time.duration_s = 0.1;
  const int drape = masses_in_front_of_the_eyes(run_scene_frames(sc, package));
  std::printf("masses in front of the eyes: combed default scene %d over its %zu frames of shake; drape %d at rest\n",
              combed, frames.size(), drape);
  EXPECT_EQ(combed, 0);
  EXPECT_GT(drape, 0);
  EXPECT_EQ(r.accuracy.max_beneath, 0);
}
