// flip_to_improve_angles and collapse_short_border_edges.
#include <gtest/gtest.h>

#include <random>

#include "geometry/collapse_short_border_edges.h"
#include "geometry/flip_to_improve_angles.h"
#include "geometry/mesh_topology.h"
#include "geometry/triangle_quality.h"

using namespace hairlod;

namespace {
// A planar grid of n x n squares, each split along one diagonal, vertices jittered.
TriMesh jittered_grid(int n, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  TriMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      m.vertices.emplace_back(i + (border ? 0 : u(rng)), j + (border ? 0 : u(rng)), 0);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.faces.emplace_back(a, b, d);
      m.faces.emplace_back(a, d, c);
    }
  return m;
}
}  // namespace

TEST(FlipToImproveAngles, RaisesTheSmallestAngleAndKeepsAreaAndTopology) {
  TriMesh m = jittered_grid(12, 0.35, 5);
  const double before = summarize(min_angles_deg(m)).min;
  const double area = surface_area(m);
  const long long flips = flip_to_improve_angles(m, FlipParams{60, 20, 50});
  EXPECT_GT(flips, 0);
  EXPECT_GT(summarize(min_angles_deg(m)).min, before);
  EXPECT_NEAR(surface_area(m), area, 1e-9);  // planar: flips never change area
  const MeshTopology t = mesh_topology(m);
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.euler_characteristic(), 1);
  for (const auto& f : m.faces)  // still counter-clockwise
    ASSERT_GT((m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).z(), 0);
}

TEST(CollapseShortBorderEdges, RemovesAShortBorderEdgeAndKeepsTheBorderVertices) {
  TriMesh m = jittered_grid(4, 0.0, 1);
  // Move a border vertex next to its neighbour: border edge (1,0)-(2,0) becomes 0.1 long.
  m.vertices[2].x() = 1.1;
  const int loops_before = static_cast<int>(boundary_loops(m).size());
  const long long n = collapse_short_border_edges(m, 0.5);
  EXPECT_EQ(n, 1);
  EXPECT_EQ(static_cast<int>(boundary_loops(m).size()), loops_before);
  EXPECT_EQ(mesh_topology(m).euler_characteristic(), 1);
  double shortest = 1e9;
  for (const auto& loop : boundary_loops(m))
    for (size_t i = 0; i < loop.size(); ++i)
      shortest = std::min(shortest, (m.vertices[loop[i]] - m.vertices[loop[(i + 1) % loop.size()]]).norm());
  EXPECT_GE(shortest, 0.5);
  // Every vertex left is one of the originals, on the grid.
  for (const auto& v : m.vertices) EXPECT_NEAR(v.y(), std::round(v.y()), 1e-12);
}
