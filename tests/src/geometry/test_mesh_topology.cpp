#include "geometry/mesh_topology.h"

#include <gtest/gtest.h>

#include "support/meshes.h"

using namespace hairlod;

TEST(MeshTopology, ClosedCubeIsOneGenusZeroSurface) {
  const MeshTopology t = mesh_topology(test::cube());
  EXPECT_EQ(t.vertices, 8);
  EXPECT_EQ(t.edges, 18);
  EXPECT_EQ(t.faces, 12);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.border_edges, 0);
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.euler_characteristic(), 2);
}

TEST(MeshTopology, RemovingAFaceOpensThreeBorderEdges) {
  TriMesh m = test::cube();
  m.faces.pop_back();
  const MeshTopology t = mesh_topology(m);
  EXPECT_EQ(t.border_edges, 3);
  EXPECT_EQ(t.euler_characteristic(), 1);  // a disc
}

TEST(MeshTopology, TwoCubesAreTwoComponents) {
  const MeshTopology t = mesh_topology(test::join(test::cube(), test::cube(Eigen::Vector3d(3, 0, 0))));
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.euler_characteristic(), 4);
}

TEST(MeshTopology, ThreeFacesOnOneEdgeAreNonManifold) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshTopology t = mesh_topology(m);
  EXPECT_EQ(t.nonmanifold_edges, 1);
  EXPECT_EQ(t.border_edges, 6);
  EXPECT_EQ(t.components, 1);
}

TEST(MeshTopology, UnreferencedVerticesDoNotCount) {
  TriMesh m = test::cube();
  m.vertices.emplace_back(9, 9, 9);
  EXPECT_EQ(mesh_topology(m).vertices, 8);
}
