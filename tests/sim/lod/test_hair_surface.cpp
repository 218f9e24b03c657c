// The cluster's generalized cylinder and the subdivided strip, on skeletons
// whose answers are known: a straight cluster around an axis is a circular
// cylinder of the three skeletons' circumradius; a straight strip stays flat
// and its width; a bent one is smooth (neighbouring normals turn by small
// angles). Also what each costs to rebuild per frame.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>

#include "gl/read_glb.h"
#include "gl/write_glb.h"
#include "sim/lod/hair_geometry.h"
#include "sim/lod/hair_surface.h"
#include "support/test_paths.h"

using namespace hairlod;
using Eigen::Vector3f;

namespace {

constexpr float kPi = 3.14159265f;

// Three skeletons of n masses around the Y axis (hanging down), at radius r,
// 120 degrees apart, each mass 3 mm below the last.
std::vector<Vector3f> cluster_skeletons(int n, float r, float twist_per_mass = 0) {
  std::vector<Vector3f> x;
  for (int s = 0; s < 3; ++s)
    for (int k = 0; k < n; ++k) {
      const float a = 2 * kPi * float(s) / 3 + twist_per_mass * float(k);
      x.emplace_back(r * std::cos(a), -0.003f * float(k), r * std::sin(a));
    }
  return x;
}

void expect_well_formed(const HairSurface& s) {
  ASSERT_EQ(s.normal.size(), s.vertices());
  ASSERT_EQ(s.tangent.size(), s.vertices());
  ASSERT_EQ(s.uv.size(), s.vertices());
  ASSERT_EQ(s.triangles.size() % 3, 0u);
  for (uint32_t i : s.triangles) ASSERT_LT(i, s.vertices());
  for (size_t i = 0; i < s.vertices(); ++i) {
    ASSERT_NEAR(s.normal[i].norm(), 1, 1e-5);
    ASSERT_NEAR(s.tangent[i].head<3>().norm(), 1, 1e-5);
    ASSERT_NEAR(s.tangent[i].head<3>().dot(s.normal[i]), 0, 1e-4);
    ASSERT_TRUE(s.tangent[i].w() == 1 || s.tangent[i].w() == -1);
    ASSERT_GE(s.uv[i].x(), -1e-6);
    ASSERT_LE(s.uv[i].x(), 1 + 1e-6);
    ASSERT_GE(s.uv[i].y(), -1e-6);
    ASSERT_LE(s.uv[i].y(), 1 + 1e-6);
  }
  // Triangles face the way their vertices' normals do (counter-clockwise from outside).
  for (size_t t = 0; t < s.triangles.size(); t += 3) {
    const Vector3f &a = s.position[s.triangles[t]], &b = s.position[s.triangles[t + 1]], &c = s.position[s.triangles[t + 2]];
    const Vector3f n = (b - a).cross(c - a);
    if (n.norm() < 1e-12f) continue;
    ASSERT_GT(n.dot(s.normal[s.triangles[t]] + s.normal[s.triangles[t + 1]] + s.normal[s.triangles[t + 2]]), 0) << "triangle " << t / 3;
  }
}

}  // namespace

TEST(ClusterSurface, StraightClusterIsACylinderThroughItsThreeSkeletons) {
  const int n = 80, ring = 12;
  const float r = 0.003f;
  const std::vector<Vector3f> x = cluster_skeletons(n, r);
  const HairSurface s = cluster_surface(&x[0], &x[size_t(n)], &x[2 * size_t(n)], n, ring);
  ASSERT_EQ(s.vertices(), size_t(n) * (ring + 1));
  ASSERT_EQ(s.triangles.size(), size_t(n - 1) * ring * 6);
  expect_well_formed(s);
  for (size_t i = 0; i < s.vertices(); ++i) {
    const Vector3f radial(s.position[i].x(), 0, s.position[i].z());
    ASSERT_NEAR(radial.norm(), r, 1e-6) << "vertex " << i;             // on the circumcircle
    ASSERT_NEAR(s.normal[i].dot(radial.normalized()), 1, 1e-5);         // normals point away from the axis
    ASSERT_NEAR(s.normal[i].y(), 0, 1e-5);
    // w (normal x tangent) is the hair's direction: down the skeletons.
    ASSERT_LT((s.normal[i].cross(s.tangent[i].head<3>()) * s.tangent[i].w()).y(), -0.99f);
  }
  // Ring j = 0 passes through the first skeleton; the seam repeats it at u = 1.
  EXPECT_LT((s.position[0] - x[0]).norm(), 1e-6);
  EXPECT_LT((s.position[ring] - x[0]).norm(), 1e-6);
  EXPECT_EQ(s.uv[ring].x(), 1.f);
  EXPECT_EQ(s.uv.back().y(), 1.f);
}

TEST(ClusterSurface, TwistedClusterFollowsItsSkeletonsAndCollinearNodesBorrowAFrame) {
  const int n = 40;
  std::vector<Vector3f> x = cluster_skeletons(n, 0.004f, 0.05f);
  // Node 10: the three skeletons in a line (degenerate circle).
  x[10] = {-0.004f, -0.03f, 0}, x[size_t(n) + 10] = {0, -0.03f, 0}, x[2 * size_t(n) + 10] = {0.004f, -0.03f, 0};
  const HairSurface s = cluster_surface(&x[0], &x[size_t(n)], &x[2 * size_t(n)], n, 8);
  ASSERT_EQ(s.vertices(), size_t(n) * 9);
  expect_well_formed(s);
  for (int k = 0; k < n; ++k) {
    if (k == 10) continue;
    EXPECT_LT((s.position[size_t(k) * 9] - x[size_t(k)]).norm(), 1e-6) << "ring " << k << " starts on skeleton a";
  }
}

TEST(StripSurface, StraightStripStaysFlatAndKeepsItsWidth) {
  const int n = 20;
  std::vector<Vector3f> x;
  for (int k = 0; k < n; ++k) x.emplace_back(0, 0.1f - 0.003f * float(k), 0.1f);  // hanging at z = 0.1, outside
  const Vector3f centre(0, 0, 0);
  const float width = 0.01f;
  for (int levels : {0, 1, 2, 3}) {
    const HairSurface s = strip_surface(make_strip_subdivision(n, levels), x.data(), centre, width);
    const int across = (1 << levels) + 1, along = (n - 1) * (1 << levels) + 1;
    ASSERT_EQ(s.vertices(), size_t(across) * size_t(along)) << levels << " levels";
    ASSERT_EQ(s.triangles.size(), size_t(across - 1) * size_t(along - 1) * 6);
    expect_well_formed(s);
    float lo = 1, hi = -1;
    for (size_t i = 0; i < s.vertices(); ++i) {
      ASSERT_NEAR(s.position[i].z(), 0.1f, 1e-6) << "flat";
      ASSERT_NEAR(s.normal[i].z(), 1, 1e-5) << "facing away from the centre";
      lo = std::min(lo, s.position[i].x()), hi = std::max(hi, s.position[i].x());
      // across = tangent x outward = (-y) x (+z) = -x: u runs towards -x,
      // v down the hair; TANGENT is -x and w (n x t) points down.
      ASSERT_NEAR(s.tangent[i].x(), -1, 1e-4);
      ASSERT_LT((s.normal[i].cross(s.tangent[i].head<3>()) * s.tangent[i].w()).y(), -0.99f);
      ASSERT_NEAR(s.uv[i].x(), (width / 2 - s.position[i].x()) / width, 1e-4);
      ASSERT_NEAR(s.uv[i].y(), (0.1f - s.position[i].y()) / (0.003f * float(n - 1)), 1e-4);
    }
    EXPECT_NEAR(hi - lo, width, 1e-6) << "its width";
  }
}

TEST(StripSurface, BentStripIsSmooth) {
  // A skeleton bent through 90 degrees over a quarter circle of radius 4 cm.
  const int n = 30;
  std::vector<Vector3f> x;
  for (int k = 0; k < n; ++k) {
    const float a = 0.5f * kPi * float(k) / float(n - 1);
    x.emplace_back(0, 0.04f * std::cos(a), 0.04f * std::sin(a) + 0.1f);
  }
  const HairSurface coarse = strip_surface(make_strip_subdivision(n, 0), x.data(), {0, 0, 0}, 0.01f);
  const HairSurface fine = strip_surface(make_strip_subdivision(n, 2), x.data(), {0, 0, 0}, 0.01f);
  expect_well_formed(fine);
  // The largest angle between the normals at the two ends of a mesh edge:
  // subdivision makes the turn in smaller steps.
  const auto max_turn = [](const HairSurface& s) {
    float worst = 0;
    for (size_t t = 0; t < s.triangles.size(); t += 3)
      for (int e = 0; e < 3; ++e) {
        const uint32_t i = s.triangles[t + size_t(e)], j = s.triangles[t + size_t(e + 1) % 3];
        worst = std::max(worst, std::acos(std::min(1.f, s.normal[i].dot(s.normal[j]))));
      }
    return worst;
  };
  const float before = max_turn(coarse), after = max_turn(fine);
  std::printf("bent strip: largest normal turn along an edge %.2f deg (control net) -> %.2f deg (2 levels)\n",
              before * 180 / kPi, after * 180 / kPi);
  EXPECT_LT(after, 0.5f * before);
}

TEST(HairSurfaces, RebuildCostPerFrame) {
  // 100 clusters of 3 x 80 masses and 100 strips of 80, rebuilt as a frame would.
  const std::vector<Vector3f> x = cluster_skeletons(80, 0.003f, 0.02f);
  const int reps = 5;
  auto t0 = std::chrono::steady_clock::now();
  size_t vertices = 0;
  for (int r = 0; r < reps; ++r)
    for (int c = 0; c < 100; ++c) vertices += cluster_surface(&x[0], &x[80], &x[160], 80, 12).vertices();
  const double cluster_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
  t0 = std::chrono::steady_clock::now();
  const StripSubdivision sub = make_strip_subdivision(80, 2);
  const double stencil_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  size_t strip_vertices = 0;
  for (int r = 0; r < reps; ++r)
    for (int c = 0; c < 100; ++c) strip_vertices += strip_surface(sub, &x[0], {0, 1, 0}, 0.01f).vertices();
  const double strip_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
  std::printf("rebuild per frame: 100 clusters %.2f ms (%zu vertices), 100 strips (2 levels) %.2f ms (%zu vertices); "
              "the strip's stencil from OpenMesh, once: %.1f ms\n",
              cluster_ms, vertices / reps, strip_ms, strip_vertices / reps, stencil_ms);
  EXPECT_EQ(vertices / reps, 100u * 80 * 13);
  EXPECT_EQ(strip_vertices / reps, 100u * 5 * (79 * 4 + 1));
}

// The three levels of one set of skeletons in one glb, checked by the
// Khronos validator: strands as lines, a cluster and a strip as textured,
// bump-mapped triangles.
TEST(HairSurfaces, EveryLevelIsValidGltf) {
  const int n = 80;
  const std::vector<Vector3f> x = cluster_skeletons(n, 0.003f, 0.02f);
  const GlPrimitive strands = strand_lines_primitive(x, n);
  const GlPrimitive cluster = surface_primitive(cluster_surface(&x[0], &x[size_t(n)], &x[2 * size_t(n)], n), "cluster");
  const GlPrimitive strip = surface_primitive(strip_surface(make_strip_subdivision(n, 2), x.data(), {0, 1, 0}, 0.01f), "strip");
  const auto path = test::temp_dir("hair_surfaces") / "levels.glb";
  write_glb(path, {strands, cluster, strip});
  const auto back = read_glb(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].name, "cluster");
  EXPECT_EQ(back[2].vertex_count(), strip.vertex_count());
  const std::string cmd = std::string("node ") + HAIRLOD_VALIDATE_GLTF_JS + " " + HAIRLOD_GLTF_VALIDATOR_DIR + " " +
                          path.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "validator found errors or warnings (see output above): " << cmd;
}
