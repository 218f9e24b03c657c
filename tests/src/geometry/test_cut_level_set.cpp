#include "geometry/cut_level_set.h"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/mesh_topology.h"
#include "geometry/triangle_quality.h"
#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {
TriMesh unit_sphere(int subdivisions) {
  SyntheticHeadParams p;
  p.cranium_semi_axes_m = Eigen::Vector3d::Constant(1.0);
  p.neck_radius_m = 0.01, p.neck_axis_z_m = 0, p.neck_bottom_y_m = -0.1;
  p.nose_height_m = p.ear_height_m = 0;
  p.subdivisions = subdivisions;
  return make_synthetic_head(p);
}
}  // namespace

TEST(CutLevelSet, SphericalCapHasTheAnalyticAreaAndOneBoundaryLoop) {
  // Cap y > h of the unit sphere: area 2 pi (1 - h).
  const TriMesh sphere = unit_sphere(6);
  for (double h : {-0.5, 0.0, 0.3, 0.8}) {
    std::vector<double> value;
    for (const auto& v : sphere.vertices) value.push_back(v.y() - h);
    const TriMesh cap = cut_level_set(sphere, value);
    EXPECT_NEAR(surface_area(cap), 2 * std::numbers::pi * (1 - h), 2e-3 * 2 * std::numbers::pi) << h;
    EXPECT_EQ(boundary_loops(cap).size(), 1u);
    EXPECT_EQ(mesh_topology(cap).euler_characteristic(), 1);
    EXPECT_EQ(mesh_topology(cap).nonmanifold_edges, 0);
    // The boundary is on the level set, or a snapped vertex within 0.2 of an edge (~0.02 here) of it.
    for (const auto& loop : boundary_loops(cap))
      for (int v : loop) ASSERT_NEAR(cap.vertices[v].y(), h, 0.2 * 0.025);
    EXPECT_GT(summarize(min_angles_deg(cap)).min, 5.0);  // no slivers from the cut
  }
}

TEST(CutLevelSet, AllPositiveKeepsEverythingAndAllNegativeNothing) {
  const TriMesh sphere = unit_sphere(2);
  EXPECT_EQ(cut_level_set(sphere, std::vector<double>(sphere.vertices.size(), 1.0)).faces.size(), sphere.faces.size());
  EXPECT_TRUE(cut_level_set(sphere, std::vector<double>(sphere.vertices.size(), -1.0)).faces.empty());
}
