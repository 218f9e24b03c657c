#include "synth/synthetic_head.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/mesh_topology.h"

using namespace hairlod;

namespace {

// Generalized winding number of a closed mesh at p (1 inside, 0 outside),
// from the exact solid angle of each triangle (Van Oosterom and Strackee 1983).
double winding_number(const TriMesh& m, const Eigen::Vector3d& p) {
  double total = 0;
  for (const auto& f : m.faces) {
    const Eigen::Vector3d a = m.vertices[f[0]] - p, b = m.vertices[f[1]] - p, c = m.vertices[f[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2 * std::atan2(num, den);
  }
  return total / (4 * std::numbers::pi);
}

double area(const TriMesh& m, int part) {
  double a = 0;
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (part < 0 || m.face_part[f] == part) {
      const auto& t = m.faces[f];
      a += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
    }
  return a;
}

}  // namespace

TEST(SyntheticHead, IsOneClosedGenusZeroSurface) {
  const TriMesh m = make_synthetic_head();
  const MeshTopology t = mesh_topology(m);
  EXPECT_EQ(t.faces, 20480);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.border_edges, 0);
  EXPECT_EQ(t.nonmanifold_edges, 0);
  EXPECT_EQ(t.euler_characteristic(), 2);
}

TEST(SyntheticHead, FacesPointOutward) {
  const TriMesh m = make_synthetic_head();
  for (const auto& f : m.faces) {
    const Eigen::Vector3d c = (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]) / 3;
    const Eigen::Vector3d n = (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]);
    ASSERT_GT(n.dot(c), 0);  // star-shaped about the origin
  }
}

TEST(SyntheticHead, VerticesLieOnTheAnalyticSurface) {
  const SyntheticHeadParams p;
  const TriMesh m = make_synthetic_head(p);
  for (const auto& v : m.vertices) ASSERT_NEAR(synthetic_head_radial_gap(p, v), 0, 1e-12);
}

TEST(SyntheticHead, AnalyticInsideTestAgreesWithTheMeshAwayFromTheSurface) {
  // Referee: the mesh's exact winding number. Near the surface the polygon
  // and the smooth surface differ by the chord error, so points within 2 mm
  // radially of the surface are not judged.
  const SyntheticHeadParams p;
  const TriMesh m = make_synthetic_head(p);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(-0.12, 0.12), y(-0.25, 0.14), z(-0.12, 0.14);
  int judged = 0, inside = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d q(x(rng), y(rng), z(rng));
    if (std::abs(synthetic_head_radial_gap(p, q)) < 0.002) continue;
    ++judged;
    const bool analytic = synthetic_head_contains(p, q);
    inside += analytic;
    ASSERT_EQ(analytic, winding_number(m, q) > 0.5) << q.transpose();
  }
  EXPECT_GT(judged, 300);
  EXPECT_GT(inside, 50);
  EXPECT_LT(inside, judged - 50);
}

TEST(SyntheticHead, ScalpIsAnAdultSizedCapThatExcludesFaceEarsAndNeck) {
  const SyntheticHeadParams p;
  const TriMesh m = make_synthetic_head(p);
  const double scalp_cm2 = area(m, 1) * 1e4;
  // Human scalp: about 600-800 cm2 (DESIGN.md). The synthetic hairline keeps
  // well clear of the ears, so it sits at the low end of that (599 cm2).
  EXPECT_GT(scalp_cm2, 500);
  EXPECT_LT(scalp_cm2, 900);
  const HeadLandmarks landmarks = synthetic_head_landmarks(p);
  auto on_surface = [&](double x, double y, double z) {
    const Eigen::Vector3d d = Eigen::Vector3d(x, y, z).normalized();
    return synthetic_head_in_scalp(p, landmarks, synthetic_head_radius(p, d) * d);
  };
  EXPECT_TRUE(on_surface(0, 1, 0));          // crown
  EXPECT_TRUE(on_surface(0, 0.2, -1));       // back of the head
  EXPECT_TRUE(on_surface(0.7, 0.7, 0));      // above the ear
  EXPECT_FALSE(on_surface(0, -0.15, 1));     // nose
  EXPECT_FALSE(on_surface(0, 0.2, 1));       // forehead
  EXPECT_FALSE(on_surface(1, -0.12, -0.05)); // ear centre
  EXPECT_FALSE(on_surface(1, 0.05, -0.05));  // ear top
  EXPECT_FALSE(on_surface(0, -1, 0));        // neck
  // One connected patch: scalp faces joined through shared edges.
  TriMesh scalp;
  scalp.vertices = m.vertices;
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (m.face_part[f] == 1) scalp.faces.push_back(m.faces[f]);
  const MeshTopology t = mesh_topology(scalp);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.euler_characteristic(), 1);  // a disc: one boundary loop, no holes
}
