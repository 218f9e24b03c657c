// The scalp pipeline on the three real-ish heads: the scan, assimp's
// human.zae and the synthetic head, against the "done when" figures.
#include "scalp_tools/preprocess.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <random>

#include "core/error.h"
#include "geometry/mesh_topology.h"
#include "geometry/triangle_quality.h"
#include "io/write_obj.h"
#include "support/test_paths.h"
#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {

// With the file's stated axes (+Y up, +Z front for these heads); the
// automatic frame is compared against them below.
PreprocessResult run(const std::filesystem::path& path, RootParams roots = {}) {
  PreprocessRequest req;
  req.import.path = path;
  req.import.frame_source = FrameSource::axes;
  req.roots = roots;
  return preprocess(req);
}

double distance_to_mesh(const TriMesh& m, const Eigen::Vector3d& p) {
  // Vertices are dense (3.5 mm) on the remeshed scalp: the nearest vertex is within ~2 mm of the nearest point.
  double best = 1e300;
  for (const auto& v : m.vertices) best = std::min(best, (v - p).norm());
  return best;
}

// Landmarks found on the isolated head from its geometry alone: the nose tip
// (most frontal point between 0.5 S and 1.3 S below the crown) and the ears
// (outermost left and right points between 0.55 S and 1.0 S below the crown).
struct Landmarks {
  Eigen::Vector3d crown, nose, left_ear, right_ear;
};
Landmarks find_landmarks(const PreprocessResult& r) {
  const double top = r.landmarks.crown.y(), s = r.landmarks.cap_breadth_m;
  Landmarks l;
  l.crown = r.landmarks.crown;
  double best_z = -1e300, best_x = -1e300, worst_x = 1e300;
  for (const auto& v : r.isolated.mesh.vertices) {
    const double t = (top - v.y()) / s;
    if (v.y() == top) l.crown = v;
    if (t > 0.5 && t < 1.3 && v.z() > best_z) best_z = v.z(), l.nose = v;
    if (t > 0.55 && t < 1.0 && v.x() > best_x) best_x = v.x(), l.left_ear = v;
    if (t > 0.55 && t < 1.0 && v.x() < worst_x) worst_x = v.x(), l.right_ear = v;
  }
  return l;
}

void expect_good_scalp(const PreprocessResult& r, const std::string& name) {
  SCOPED_TRACE(name);
  const double area_cm2 = r.scalp_area_m2 * 1e4;
  EXPECT_GT(area_cm2, 500);
  EXPECT_LT(area_cm2, 900);
  EXPECT_EQ(r.separated.boundary_loops, 1);
  EXPECT_EQ(boundary_loops(r.remeshed.mesh).size(), 1u);
  EXPECT_EQ(mesh_topology(r.remeshed.mesh).components, 1);
  // Remeshed quality: every min angle >= 20 degrees, 95% >= 30; Hausdorff < 0.5 mm.
  const std::vector<double> angles = min_angles_deg(r.remeshed.mesh);
  EXPECT_GE(*std::min_element(angles.begin(), angles.end()), 20.0);
  EXPECT_GE(std::count_if(angles.begin(), angles.end(), [](double a) { return a >= 30; }), 0.95 * angles.size());
  EXPECT_LT(r.remeshed.hausdorff_m + kHausdorffErrorBound_m, 0.5e-3);
  // Landmarks: crown in, face and ears out.
  const Landmarks l = find_landmarks(r);
  std::printf("%s: scalp %.0f cm2, min angle %.1f, p5 %.1f, Hausdorff %.3f mm; distance to scalp: crown %.1f mm, "
              "nose %.1f mm, ears %.1f / %.1f mm\n",
              name.c_str(), area_cm2, *std::min_element(angles.begin(), angles.end()), summarize(angles).p5,
              r.remeshed.hausdorff_m * 1e3, distance_to_mesh(r.remeshed.mesh, l.crown) * 1e3,
              distance_to_mesh(r.remeshed.mesh, l.nose) * 1e3, distance_to_mesh(r.remeshed.mesh, l.left_ear) * 1e3,
              distance_to_mesh(r.remeshed.mesh, l.right_ear) * 1e3);
  EXPECT_LT(distance_to_mesh(r.remeshed.mesh, l.crown), 0.003);
  EXPECT_GT(distance_to_mesh(r.remeshed.mesh, l.nose), 0.03);
  EXPECT_GT(distance_to_mesh(r.remeshed.mesh, l.left_ear), 0.01);
  EXPECT_GT(distance_to_mesh(r.remeshed.mesh, l.right_ear), 0.01);
}

}  // namespace

TEST(PreprocessHeads, LeePerrySmithScan) {
  ASSERT_TRUE(test::have(test::lee_perry_smith()));
  expect_good_scalp(run(test::lee_perry_smith()), "lee_perry_smith");
}

TEST(PreprocessHeads, HumanZaeFullBody) {
  ASSERT_TRUE(test::have(test::human_zae()));
  const PreprocessResult r = run(test::human_zae());
  expect_good_scalp(r, "human.zae");
  // The body is gone: the isolated head stays within ~2 skull-cap breadths of the crown.
  const Bounds3 b = bounds(r.isolated.mesh.vertices);
  EXPECT_LT(b.extent().y(), 2.0 * r.landmarks.cap_breadth_m);
  EXPECT_LT(b.extent().x(), 0.4);  // no arms
}

TEST(PreprocessHeads, SyntheticHeadMatchesItsKnownScalp) {
  const SyntheticHeadParams p;
  const PreprocessResult r = run(test::synthetic_head_obj());
  expect_good_scalp(r, "synthetic");
  // Landmarks found from the mesh against the exact ones.
  const HeadLandmarks exact = synthetic_head_landmarks(p);
  EXPECT_LT((r.landmarks.crown - exact.crown).norm(), 0.002);
  EXPECT_NEAR(r.landmarks.cap_breadth_m, exact.cap_breadth_m, 0.01 * exact.cap_breadth_m);
  // Symmetric difference of the found and the known scalp, as a share of the
  // known area, by seeded area-uniform samples of the analytic surface: a
  // sample is in the found scalp when it lies within 1 mm of the remeshed scalp
  // (the surface's own chord error is 0.2 mm, the remeshed vertex spacing 3.5 mm).
  SyntheticHeadParams fine_params = p;
  fine_params.subdivisions = 7;
  const TriMesh fine = make_synthetic_head(fine_params);
  std::vector<double> cumulative;
  double total = 0;
  for (const auto& f : fine.faces) {
    total += 0.5 * (fine.vertices[f[1]] - fine.vertices[f[0]]).cross(fine.vertices[f[2]] - fine.vertices[f[0]]).norm();
    cumulative.push_back(total);
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  int known = 0, differ = 0;
  const int samples = 4000;
  for (int i = 0; i < samples; ++i) {
    const int f = static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total) - cumulative.begin());
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const auto& t = fine.faces[f];
    Eigen::Vector3d q = fine.vertices[t[0]] + a * (fine.vertices[t[1]] - fine.vertices[t[0]]) + b * (fine.vertices[t[2]] - fine.vertices[t[0]]);
    q *= synthetic_head_radius(p, q) / q.norm();  // onto the analytic surface
    const bool truth = synthetic_head_in_scalp(p, exact, q);
    const bool found = distance_to_mesh(r.remeshed.mesh, q) < 0.0025;
    known += truth;
    differ += truth != found;
  }
  ASSERT_GT(known, 0);
  std::printf("synthetic: symmetric difference %d of %d known-scalp samples (%.2f%%)\n", differ, known, 100.0 * differ / known);
  EXPECT_LT(static_cast<double>(differ) / known, 0.05) << differ << " of " << known << " known-scalp samples";
}

TEST(PreprocessHeads, RootCountIsWithinTwoPercentOfTheRequestAndRootsLieOnTheScalp) {
  const PreprocessResult r = run(test::synthetic_head_obj());
  const TriMesh& scalp = r.remeshed.mesh;
  for (long long n : {100LL, 1000LL, 25000LL, 120000LL})
    for (Subdivision s : {Subdivision::centroid, Subdivision::midpoint}) {
      RootParams rp;
      rp.count = n;
      rp.scheme = s;
      const RootSet roots = place_roots(scalp, rp);
      EXPECT_NEAR(static_cast<double>(roots.size()), n, 0.02 * n) << subdivision_name(s);
      for (size_t i = 0; i < roots.size(); i += 97) {
        const auto& t = scalp.faces[roots.face[i]];
        const Eigen::Vector3d& w = roots.barycentric[i];
        ASSERT_NEAR(w.sum(), 1.0, 1e-12);
        ASSERT_GT(w.minCoeff(), 0.0);
        const Eigen::Vector3d p = w[0] * scalp.vertices[t[0]] + w[1] * scalp.vertices[t[1]] + w[2] * scalp.vertices[t[2]];
        ASSERT_LT((p - roots.position[i]).norm(), 1e-12);
        ASSERT_NEAR(roots.normal[i].norm(), 1.0, 1e-9);
        ASSERT_NEAR(roots.normal[i].dot(roots.tangent[i]), 0.0, 1e-9);
        ASSERT_GT(roots.normal[i].dot(roots.position[i] - r.landmarks.crown + Eigen::Vector3d(0, 0.1, 0)), 0);  // outward
      }
    }
}

TEST(PreprocessHeads, GroupAndFaceListOverridesChooseTheSameScalp) {
  // The synthetic OBJ's group "scalp" holds the faces whose centroid is analytic scalp.
  PreprocessRequest by_group;
  by_group.import.path = test::synthetic_head_obj();
  by_group.scalp_override.group = "scalp";
  by_group.remesh_enabled = false;
  const PreprocessResult g = preprocess(by_group);
  EXPECT_EQ(g.separated.method, "group");
  EXPECT_EQ(g.separated.boundary_loops, 1);

  const auto list = test::temp_dir("face_list") / "faces.txt";
  {
    std::ofstream out(list);
    const ImportResult head = import_mesh(by_group.import);
    for (size_t f = 0; f < head.mesh.faces.size(); ++f)
      if (head.mesh.parts[head.mesh.face_part[f]].name == "scalp") out << f << (f % 2 ? "\n" : ",");
  }
  PreprocessRequest by_list = by_group;
  by_list.scalp_override = {};
  by_list.scalp_override.faces = list;
  const PreprocessResult l = preprocess(by_list);
  EXPECT_EQ(l.separated.method, "faces");
  EXPECT_EQ(l.remeshed.mesh.faces.size(), g.remeshed.mesh.faces.size());
  EXPECT_NEAR(l.scalp_area_m2, g.scalp_area_m2, 1e-12);
  // And the automatic hairline on whole faces picks the same triangles.
  PreprocessRequest automatic = by_group;
  automatic.scalp_override = {};
  EXPECT_NEAR(preprocess(automatic).scalp_area_m2, g.scalp_area_m2, 0.01 * g.scalp_area_m2);
}

TEST(PreprocessHeads, OmitHiddenDropsRootsLowOnTheHead) {
  PreprocessRequest req;
  req.import.path = test::synthetic_head_obj();
  req.roots.count = 20000;
  const PreprocessResult all = preprocess(req);
  req.omit_hidden_depth = 0.9;
  const PreprocessResult visible = preprocess(req);
  const double floor_y = visible.landmarks.crown.y() - 0.9 * visible.landmarks.cap_breadth_m;
  EXPECT_NEAR(static_cast<double>(visible.roots.size()), 20000, 400);  // the count goes to what is visible
  EXPECT_LT(visible.roots.area_m2, 0.9 * all.roots.area_m2);
  for (size_t i = 0; i < visible.roots.size(); ++i) ASSERT_GT(visible.roots.position[i].y(), floor_y - 0.005);
  double lowest = 1e9;
  for (const auto& p : all.roots.position) lowest = std::min(lowest, p.y());
  EXPECT_LT(lowest, floor_y - 0.01);  // without the option, roots do go that low
}

TEST(PreprocessHeads, UvMaskChoosesTheScalp) {
  ASSERT_TRUE(test::have(test::lee_perry_smith()));
  const auto dir = test::temp_dir("mask");
  auto write_pgm = [&](const std::string& name, unsigned char level) {
    std::ofstream out(dir / name, std::ios::binary);
    out << "P5\n32 32\n255\n" << std::string(32 * 32, static_cast<char>(level));
    return dir / name;
  };
  PreprocessRequest req;
  req.import.path = test::lee_perry_smith();
  req.roots.count = 1000;
  req.remesh_enabled = false;
  req.scalp_override.mask = write_pgm("white.pgm", 255);
  const PreprocessResult white = preprocess(req);
  EXPECT_EQ(white.separated.method, "mask");
  EXPECT_EQ(white.separated.boundary_loops, 1);
  // All white: every face of the isolated head, more than the hairline's scalp.
  EXPECT_EQ(white.separated.mesh.faces.size(), white.isolated.mesh.faces.size());
  req.scalp_override.mask = write_pgm("black.pgm", 0);
  EXPECT_THROW(preprocess(req), Error);
}

TEST(PreprocessHeads, AutomaticFrameGivesTheScalpOfTheStatedAxesWithinTwoPercent) {
  struct Case {
    std::filesystem::path path;
    HeadFrame axes;
  };
  for (const Case& c : {Case{test::lee_perry_smith(), {}}, Case{test::human_zae(), {}},
                        Case{test::synthetic_head_obj(), {}}, Case{test::bangs_head(), {{0, +1}, {1, -1}}}}) {
    SCOPED_TRACE(c.path.filename().string());
    ASSERT_TRUE(test::have(c.path));
    PreprocessRequest stated;
    stated.import.path = c.path;
    stated.import.frame_source = FrameSource::axes;
    stated.import.frame = c.axes;
    stated.roots.count = 1000;
    PreprocessRequest automatic = stated;
    automatic.import.frame_source = FrameSource::automatic;
    const PreprocessResult a = preprocess(automatic), s = preprocess(stated);
    std::printf("%s: scalp %.1f cm2 automatic, %.1f cm2 with the stated axes (%+.2f%%)\n",
                c.path.filename().c_str(), a.scalp_area_m2 * 1e4, s.scalp_area_m2 * 1e4,
                100 * (a.scalp_area_m2 / s.scalp_area_m2 - 1));
    EXPECT_NEAR(a.scalp_area_m2, s.scalp_area_m2, 0.02 * s.scalp_area_m2);
    for (const Gate& g : a.gates) EXPECT_TRUE(g.pass) << g.message();
  }
}

TEST(PreprocessHeads, TurnedAndRescaledFilesGiveTheSameScalpWithNoFlags) {
  // End to end through files: each head written turned by a seeded random
  // rotation and in a random unit, preprocessed with no flags.
  std::mt19937 rng(29);
  std::normal_distribution<double> g;
  std::uniform_int_distribution<int> pick_unit(0, 4);
  for (const auto& path : {test::lee_perry_smith(), test::human_zae(), test::synthetic_head_obj(), test::bangs_head()}) {
    SCOPED_TRACE(path.filename().string());
    ASSERT_TRUE(test::have(path));
    PreprocessRequest plain;
    plain.import.path = path;
    plain.roots.count = 1000;
    const PreprocessResult base = preprocess(plain);
    const auto dir = test::temp_dir(path.stem().string());
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::Matrix3d turn = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
      const LengthUnit unit = kAllUnits[pick_unit(rng)];
      TriMesh turned = base.imported.mesh;  // metres, head frame
      turned.corner_uv.clear();
      for (auto& v : turned.vertices) v = turn * v / metres_per_unit(unit);
      const auto file = dir / ("turned_" + std::to_string(trial) + ".obj");
      write_obj(turned, file);
      PreprocessRequest req = plain;
      req.import.path = file;
      const PreprocessResult r = preprocess(req);
      EXPECT_EQ(r.imported.report.units, unit);
      EXPECT_NEAR(r.scalp_area_m2, base.scalp_area_m2, 0.02 * base.scalp_area_m2) << "trial " << trial;
      // The frame found maps the turned file back onto the unturned head frame.
      const Eigen::Matrix3d back = r.imported.report.frame.rotation * turn;
      EXPECT_GT(back(1, 1), std::cos(5 * 3.14159265358979 / 180)) << "trial " << trial;
      EXPECT_GT(back(2, 2), std::cos(5 * 3.14159265358979 / 180)) << "trial " << trial;
      std::printf("%s turn %d (%s): scalp %.1f cm2 against %.1f, up off by %.2f deg\n", path.filename().c_str(), trial,
                  unit_name(unit).c_str(), r.scalp_area_m2 * 1e4, base.scalp_area_m2 * 1e4,
                  std::acos(std::min(1.0, back(1, 1))) * 180 / 3.14159265358979);
    }
  }
}
