// The bangs groom (CT2Hair capture) on the package of its own head: every
// root counted where it went, the strands resampled along their curves, a
// groom in another unit brought in by the scene's unit or refused with the
// fix named, a style that holds at rest with the sag-free start (and sags
// without: the comparison), and a head turn the groom follows.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "geometry/closest_on_triangle.h"
#include "io/import_mesh.h"
#include "io/read_groom.h"
#include "io/write_obj.h"
#include "sim/scene/bind_groom.h"
#include "io/write_hair.h"
#include "sim/scene/run_scene.h"
#include "support/packages.h"
#include "support/test_paths.h"

using namespace hairlod;

namespace {

// The bangs head preprocessed as a user would: automatic frame and unit.
const std::filesystem::path& bangs_package() {
  static const std::filesystem::path dir = [] {
    PreprocessRequest req;
    req.import.path = test::bangs_head();
    return test::written_package("groom", req);
  }();
  return dir;
}

Scene bangs_scene() {
  Scene sc;
  sc.package = bangs_package();
  sc.groom.file = test::bangs_groom();
  sc.hair.masses = 32;
  sc.motion.preset = MotionPreset::none;
  sc.time.substeps = 2, sc.time.duration_s = 3.0;
  sc.integrator = Integrator::ftl;
  sc.contact = ContactResponse::projection;
  sc.collision.scalp = ScalpMethod::swept;
  return sc;
}

double arc_length(const std::vector<Eigen::Vector3d>& x, size_t first, size_t count) {
  double l = 0;
  for (size_t i = first + 1; i < first + count; ++i) l += (x[i] - x[i - 1]).norm();
  return l;
}

struct Movement {
  double median_m = 0, max_m = 0;
};

// Each mass's largest distance from where it was at frame 0, over the run.
Movement movement(const std::vector<RunFrame>& frames) {
  std::vector<double> far(frames.front().positions.size(), 0.0);
  for (const RunFrame& f : frames)
    for (size_t i = 0; i < far.size(); ++i)
      far[i] = std::max(far[i], double((f.positions[i] - frames.front().positions[i]).norm()));
  Movement m;
  m.max_m = *std::max_element(far.begin(), far.end());
  std::nth_element(far.begin(), far.begin() + std::ptrdiff_t(far.size() / 2), far.end());
  m.median_m = far[far.size() / 2];
  return m;
}

}  // namespace

TEST(Groom, BangsRootsAreBoundAndCountedAndItsStrandsKeepTheirCurves) {
  ASSERT_TRUE(test::have(test::bangs_head()));
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const Package package = read_package(bangs_package());
  const HairStrands groom = read_groom(test::bangs_groom());
  GroomBinding b;
  b.head_from_file = head_from_file_of_package(bangs_package());
  const BoundGroom g = bind_groom(groom, package, b);
  std::printf("bangs: %d roots on the scalp, %d on the head, %d off, %d too short; %zu kept\n", g.on_scalp, g.on_head,
              g.off, g.too_short, g.source.size());
  EXPECT_EQ(g.on_scalp + g.on_head + g.off + g.too_short, 100);
  EXPECT_GE(g.on_scalp, 70);  // the hairline test finds 98 % of the roots near the head on the scalp
  EXPECT_EQ(g.source.size(), size_t(100 - g.dropped));
  const HairState& s = g.state;
  ASSERT_EQ(s.strands(), int(g.source.size()));
  for (int k = 0; k < s.strands(); ++k) {
    const bool scalp = g.place[size_t(g.source[size_t(k)])] == RootPlace::scalp;
    const TriMesh& surface = scalp ? package.scalp : package.head;
    const auto& t = surface.faces[size_t(g.face[size_t(k)])];
    const Eigen::Vector3d& w = g.barycentric[size_t(k)];
    const Eigen::Vector3d on = w[0] * surface.vertices[t[0]] + w[1] * surface.vertices[t[1]] + w[2] * surface.vertices[t[2]];
    EXPECT_LT((on - s.root_head[size_t(k)]).norm(), 1e-9) << "strand " << k;  // face and barycentrics give the root
    EXPECT_LT(distance_to_mesh(surface, s.root_head[size_t(k)]), 1e-9);
    // Resampled along the curve: no longer than the file's polyline, and at most 10 % shorter.
    const int src = g.source[size_t(k)];
    std::vector<Eigen::Vector3d> line;
    for (int q = groom.first_point[size_t(src)]; q < groom.first_point[size_t(src) + 1]; ++q)
      line.push_back(b.head_from_file * groom.points[size_t(q)]);
    const double original = arc_length(line, 0, line.size());
    const double resampled = arc_length(s.x, size_t(k) * 32, 32);
    EXPECT_LE(resampled, original * (1 + 1e-9));
    EXPECT_GE(resampled, 0.9 * original);
    for (size_t m = 1; m < 32; ++m) {
      const size_t i = size_t(k) * 32 + m;
      EXPECT_NEAR(s.rest(i), (s.x[i] - s.x[i - 1]).norm(), 1e-12);
    }
  }
}

TEST(Groom, AGroomInAnotherUnitIsBroughtInByItsUnitOrRefusedNamingTheFix) {
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const Package package = read_package(bangs_package());
  HairStrands groom = read_groom(test::bangs_groom());
  GroomBinding b;
  b.head_from_file = head_from_file_of_package(bangs_package());
  const BoundGroom mm = bind_groom(groom, package, b);
  for (auto& p : groom.points) p *= 0.1;  // the same groom in centimetres
  try {
    bind_groom(groom, package, b);
    ADD_FAILURE() << "a groom ten times too small was bound";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("units"), std::string::npos) << e.what();
  }
  b.head_from_file *= 10;  // its unit: cm
  const BoundGroom cm = bind_groom(groom, package, b);
  ASSERT_EQ(cm.state.x.size(), mm.state.x.size());
  for (size_t i = 0; i < cm.state.x.size(); ++i) EXPECT_LT((cm.state.x[i] - mm.state.x[i]).norm(), 1e-9);
}

// The measure: a groom left at rest for 3 s moves its points by at
// most 1 mm median and 5 mm max with the sag-free start; without it (the
// style as the shape force's rest) it sags, for comparison.
// As a user's files may come: the head and its groom turned by an arbitrary
// rotation and written in centimetres (an OBJ, a HAIR file). Preprocessed
// with the automatic frame and unit, the package brings the groom onto its
// head as the original does: the same roots on the scalp (within 2) and every
// bound root within 3 mm of where the original's went, in the head frame.
TEST(Groom, ATurnedGroomInCentimetresLandsOnItsTurnedHeadAsTheOriginal) {
  ASSERT_TRUE(test::have(test::bangs_head()));
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(2.2, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  ImportRequest raw;  // the file's own axes, in metres
  raw.path = test::bangs_head(), raw.frame_source = FrameSource::matrix, raw.units = LengthUnit::mm;
  TriMesh head = import_mesh(raw).mesh;
  for (auto& v : head.vertices) v = 100.0 * (turn * v);  // turned, in cm
  const auto dir = test::temp_dir("groom_turned_files");
  write_obj(head, dir / "bangs_turned_cm.obj");
  HairStrands groom = read_groom(test::bangs_groom());
  std::vector<int> counts;
  std::vector<Eigen::Vector3f> points;
  for (size_t k = 0; k < groom.size(); ++k) counts.push_back(groom.count(k));
  for (const auto& p : groom.points) points.push_back((0.1 * (turn * p)).cast<float>());  // mm -> cm, turned
  write_hair(dir / "bangs_turned_cm.hair", counts, points, "turned, cm");

  PreprocessRequest req;
  req.import.path = dir / "bangs_turned_cm.obj";
  const std::filesystem::path package = test::written_package("groom_turned", req);
  GroomBinding b;
  b.head_from_file = head_from_file_of_package(package);
  // The unit found (cm) is in head_from_file: 1 file unit = 0.01 m.
  ASSERT_NEAR(b.head_from_file.row(0).norm(), 0.01, 1e-12);
  const BoundGroom turned = bind_groom(read_groom(dir / "bangs_turned_cm.hair"), read_package(package), b);
  b.head_from_file = head_from_file_of_package(bangs_package());
  const BoundGroom original = bind_groom(read_groom(test::bangs_groom()), read_package(bangs_package()), b);
  std::printf("turned and in cm: %d roots on the scalp, %d on the head, %d off; the original %d, %d, %d\n",
              turned.on_scalp, turned.on_head, turned.off, original.on_scalp, original.on_head, original.off);
  EXPECT_NEAR(turned.on_scalp, original.on_scalp, 2);
  ASSERT_EQ(turned.source.size(), original.source.size());
  double worst = 0;
  for (size_t k = 0; k < turned.source.size(); ++k)
    worst = std::max(worst, (turned.state.root_head[k] - original.state.root_head[k]).norm());
  std::printf("bound roots: at most %.2f mm from the original's, head frame\n", 1e3 * worst);
  EXPECT_LT(worst, 3e-3);
}

TEST(Groom, BangsAtRestHoldsItsShapeWithTheSagFreeStartAndSagsWithout) {
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const Package package = read_package(bangs_package());
  Scene sc = bangs_scene();
  const Movement sag_free = movement(run_scene_frames(sc, package));
  sc.hair.rest_shape = RestShape::geometric;
  const Movement geometric = movement(run_scene_frames(sc, package));
  std::printf("bangs at rest for 3 s: sag-free start moves its masses %.4f mm median, %.4f mm max; without "
              "(geometric rest) %.2f mm median, %.2f mm max\n",
              1e3 * sag_free.median_m, 1e3 * sag_free.max_m, 1e3 * geometric.median_m, 1e3 * geometric.max_m);
  EXPECT_LE(sag_free.median_m, 1e-3);
  EXPECT_LE(sag_free.max_m, 5e-3);
  EXPECT_GT(geometric.median_m, 1e-3);  // the start matters: without it the style sags past the target
}

TEST(Groom, BangsFollowsAHeadTurnOutsideTheHeadAtItsLength) {
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const Package package = read_package(bangs_package());
  Scene sc = bangs_scene();
  sc.motion.preset = MotionPreset::turn;
  sc.motion.amplitude_deg = 60, sc.motion.frequency_hz = 1;
  RunSummary r;
  const std::vector<RunFrame> frames = run_scene_frames(sc, package, &r);
  ASSERT_FALSE(r.blow_up) << r.blow_up->message();
  ASSERT_TRUE(r.groom);
  EXPECT_EQ(r.accuracy.max_beneath, 0);
  EXPECT_LT(r.accuracy.max_stretch, 1e-6);
  // The roots ride with the head: each frame's root is the pose times its frame-0 place in the head.
  const Eigen::Isometry3d start_inv = frames.front().pose.inverse();
  double moved = 0;
  for (const RunFrame& f : frames)
    for (size_t k = 0; k < f.positions.size(); k += 32) {
      const Eigen::Vector3d head = start_inv * frames.front().positions[k].cast<double>();
      EXPECT_LT((f.pose * head - f.positions[k].cast<double>()).norm(), 1e-6);
      moved = std::max(moved, double((f.positions[k] - frames.front().positions[k]).norm()));
    }
  EXPECT_GT(moved, 0.05);  // the turn moved them (60 degrees)
}
