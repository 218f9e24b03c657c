// Automatic head frame: every head we have, turned by seeded random
// rotations and scaled by a random unit, comes back to the frame of its
// unturned run; spheres and eggs are refused.
#include "geometry/estimate_head_frame.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/error.h"
#include "geometry/mesh_topology.h"
#include "io/import_mesh.h"
#include "synth/synthetic_head.h"
#include "support/test_paths.h"

using namespace hairlod;

namespace {

struct Head {
  std::string name;
  std::filesystem::path path;
  HeadFrame convention;  // the file's axes as its README states them
};

std::vector<Head> heads() {
  return {{"lee_perry_smith", test::lee_perry_smith(), {}},
          {"human.zae", test::human_zae(), {}},
          {"synthetic", test::synthetic_head_obj(), {}},
          {"bangs", test::bangs_head(), {{0, +1}, {1, -1}}}};
}

// The file as it is: its own coordinates (no frame applied), its own unit.
TriMesh file_mesh(const std::filesystem::path& path) {
  ImportRequest r;
  r.path = path;
  r.units = LengthUnit::m;
  r.frame_source = FrameSource::axes;  // +Y, +Z: the identity
  return import_mesh(r).mesh;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / 3.14159265358979323846;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

}  // namespace

TEST(EstimateHeadFrame, EveryHeadTurnedAndScaledComesBackToItsFrame) {
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> pick_unit(0, 4);
  for (const Head& h : heads()) {
    SCOPED_TRACE(h.name);
    ASSERT_TRUE(test::have(h.path));
    const TriMesh mesh = file_mesh(h.path);
    const FrameEstimate plain = estimate_head_frame(mesh);
    const Eigen::Matrix3d convention = *head_from_file(h.convention);
    std::printf("%s: up %.1f deg, front %.1f deg from the file's stated axes; symmetry misfit %.4f, ratio %.2f, "
                "detail front %.3f up %.3f S, confidence %.2f\n",
                h.name.c_str(), angle_deg(plain.head_from_file.row(1), convention.row(1)),
                angle_deg(plain.head_from_file.row(2), convention.row(2)), plain.symmetry_misfit, plain.symmetry_ratio,
                plain.detail_front, plain.detail_up, plain.confidence);
    EXPECT_LT(angle_deg(plain.head_from_file.row(1), convention.row(1)), 15.0);
    EXPECT_LT(angle_deg(plain.head_from_file.row(2), convention.row(2)), 15.0);
    double worst = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Matrix3d turn = random_rotation(rng);
      const double scale = metres_per_unit(kAllUnits[pick_unit(rng)]);
      TriMesh turned = mesh;
      for (auto& v : turned.vertices) v = turn * v / scale;
      const FrameEstimate e = estimate_head_frame(turned);
      // e maps turned file coordinates to the head: e * turn should be plain's.
      const Eigen::Matrix3d back = e.head_from_file * turn;
      const double up = angle_deg(back.row(1), plain.head_from_file.row(1));
      const double front = angle_deg(back.row(2), plain.head_from_file.row(2));
      worst = std::max({worst, up, front});
      EXPECT_LT(up, 5.0) << "trial " << trial;
      EXPECT_LT(front, 5.0) << "trial " << trial;
    }
    std::printf("%s: worst up/front deviation over 20 turns and units %.3f deg\n", h.name.c_str(), worst);
  }
}

namespace {

// A geodesic-ish sphere: the synthetic head's sphere before any radius function, scaled per axis.
TriMesh ellipsoid(const Eigen::Vector3d& semi_axes) {
  SyntheticHeadParams p;
  p.subdivisions = 4;
  TriMesh m = make_synthetic_head(p);
  for (auto& v : m.vertices) v = v.normalized().cwiseProduct(semi_axes);
  return m;
}

void expect_refused(const TriMesh& m, const std::string& what) {
  try {
    estimate_head_frame(m);
    ADD_FAILURE() << what << ": no error";
  } catch (const Error& e) {
    const std::string message = e.what();
    std::printf("%s: %s\n", what.c_str(), message.c_str());
    EXPECT_NE(message.find("--up"), std::string::npos) << message;
    EXPECT_NE(message.find("--front"), std::string::npos) << message;
  }
}

}  // namespace

TEST(EstimateHeadFrame, SpheresEggsAndCutHeadsAreRefusedNamingTheFlags) {
  expect_refused(ellipsoid({0.1, 0.1, 0.1}), "sphere");
  expect_refused(ellipsoid({0.08, 0.12, 0.08}), "egg standing");
  expect_refused(ellipsoid({0.08, 0.08, 0.12}), "egg lying");
  expect_refused(ellipsoid({0.07, 0.11, 0.09}), "featureless ellipsoid");
  // The scan cut below the eyes: the face's detail is gone with the face.
  ASSERT_TRUE(test::have(test::lee_perry_smith()));
  const TriMesh scan = file_mesh(test::lee_perry_smith());
  const double top = bounds(scan.vertices).max.y();
  std::vector<int> cap;
  for (int f = 0; f < static_cast<int>(scan.faces.size()); ++f)
    if (scan.vertices[scan.faces[f][0]].y() > top - 0.09) cap.push_back(f);
  expect_refused(submesh(scan, cap), "scan cut at the brow");
}

TEST(EstimateHeadFrame, NoisySurfacesKeepTheirFrameOrAreRefused) {
  // Scan noise: every vertex moved by seeded Gaussian noise of 1 mm (per
  // axis). The real heads keep their frame; the synthetic head, mirror-
  // symmetric front to back but for its nose, ears and neck, may be refused
  // (its planes become alike under the noise), but never turned wrong.
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (const Head& h : heads()) {
    SCOPED_TRACE(h.name);
    ASSERT_TRUE(test::have(h.path));
    TriMesh mesh = file_mesh(h.path);
    const double metre = h.name == "bangs" ? 1000 : 1;  // the bangs head is in millimetres
    const FrameEstimate clean = estimate_head_frame(mesh);
    for (auto& v : mesh.vertices) v += metre * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    try {
      const FrameEstimate noisy = estimate_head_frame(mesh);
      const double up = angle_deg(noisy.head_from_file.row(1), clean.head_from_file.row(1));
      const double front = angle_deg(noisy.head_from_file.row(2), clean.head_from_file.row(2));
      std::printf("%s with 1 mm noise: up %.2f deg, front %.2f deg from the clean frame\n", h.name.c_str(), up, front);
      EXPECT_LT(up, 5.0);
      EXPECT_LT(front, 5.0);
    } catch (const Error& e) {
      std::printf("%s with 1 mm noise: refused: %s\n", h.name.c_str(), e.what());
      EXPECT_EQ(h.name, "synthetic") << "a real head refused under 1 mm noise";
    }
  }
}

TEST(EstimateHeadFrame, TwoSpecksAKilometreApartAreRefusedCheaply) {
  // A tiny surface spread far: the point grid must not grow with the spread.
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}, {1000, 0, 0}, {1000, 1e-3, 0}, {1000, 0, 1e-3}};
  m.faces = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_THROW(estimate_head_frame(m), Error);
}
