#include "geometry/weld_vertices.h"

#include <gtest/gtest.h>

#include <random>

#include "geometry/mesh_topology.h"
#include "support/meshes.h"
#include "synth/synthetic_head.h"

using namespace hairlod;

TEST(WeldVertices, SeamSplitHeadBecomesClosedAgain) {
  SyntheticHeadParams p;
  p.subdivisions = 3;
  const TriMesh head = make_synthetic_head(p);
  const TriMesh split = test::split_at_every_edge(head);
  ASSERT_EQ(mesh_topology(split).components, static_cast<int>(head.faces.size()));
  const WeldResult w = weld_vertices(split);
  const MeshTopology t = mesh_topology(w.mesh);
  EXPECT_EQ(t.vertices, static_cast<long long>(head.vertices.size()));
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.border_edges, 0);
  EXPECT_EQ(t.euler_characteristic(), 2);
  EXPECT_EQ(w.merged_vertices, static_cast<long long>(split.vertices.size() - head.vertices.size()));
  EXPECT_EQ(w.degenerate_faces, 0);
}

TEST(WeldVertices, MergesWithinToleranceAndKeepsApartBeyondIt) {
  // Cube diagonal sqrt(3): the default tolerance is 1.7e-7 absolute.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (double jitter : {1e-9, 1e-5}) {
    TriMesh m = test::split_at_every_edge(test::cube());
    for (auto& v : m.vertices) v += jitter * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    const WeldResult w = weld_vertices(m);
    if (jitter < 1e-7)
      EXPECT_EQ(w.mesh.vertices.size(), 8u) << "jitter " << jitter;
    else
      EXPECT_EQ(w.mesh.vertices.size(), 36u) << "jitter " << jitter;
  }
}

TEST(WeldVertices, DropsCollapsedAndZeroAreaFacesAndUnusedVertices) {
  TriMesh m = test::cube();
  m.vertices.push_back(m.vertices[0]);                 // duplicate of vertex 0
  m.vertices.emplace_back(0.5, 0, 0);                  // on the edge 0-1
  m.vertices.emplace_back(5, 5, 5);                    // unused
  m.faces.emplace_back(0, 8, 1);                       // collapses after welding
  m.faces.emplace_back(0, 9, 1);                       // zero area (collinear)
  const WeldResult w = weld_vertices(m);
  EXPECT_EQ(w.degenerate_faces, 2);
  EXPECT_EQ(w.mesh.faces.size(), 12u);
  EXPECT_EQ(w.mesh.vertices.size(), 8u);
  EXPECT_EQ(w.merged_vertices, 1);
  EXPECT_EQ(w.unused_vertices, 2);
}

TEST(WeldVertices, KeepsUvsAndPartsPerFace) {
  TriMesh m = test::cube();
  m.parts = {{"a", ""}, {"b", ""}};
  for (size_t f = 0; f < m.faces.size(); ++f) {
    m.face_part.push_back(static_cast<int>(f % 2));
    for (int k = 0; k < 3; ++k) m.corner_uv.emplace_back(static_cast<float>(f), static_cast<float>(k));
  }
  m.faces.insert(m.faces.begin(), Eigen::Vector3i(0, 0, 1));  // dropped, shifts the rest
  m.face_part.insert(m.face_part.begin(), 1);
  m.corner_uv.insert(m.corner_uv.begin(), 3, Eigen::Vector2f(-1, -1));
  const WeldResult w = weld_vertices(m);
  ASSERT_EQ(w.mesh.faces.size(), 12u);
  ASSERT_EQ(w.mesh.corner_uv.size(), 36u);
  for (int f = 0; f < 12; ++f) {
    EXPECT_EQ(w.mesh.face_part[f], f % 2);
    EXPECT_EQ(w.mesh.corner_uv[3 * f + 2], Eigen::Vector2f(static_cast<float>(f), 2.f));
  }
}
