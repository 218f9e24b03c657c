// Beneath a surface or not, by the parity of a ray's crossings
// (collision/surface_crossings.h), against analytic answers: a closed
// geodesic sphere (inside iff |p| < r), the same sphere open below (a neck),
// and its cap alone (a scalp: beneath iff in the sphere under the cap),
// with points far from the surface by more than the chord sag so the mesh
// and the sphere agree; and rays aimed exactly through a vertex and along
// an edge, where the parity is ambiguous and the ray must be turned.
#include "collision/surface_crossings.h"

#include <gtest/gtest.h>

#include <random>

#include "synth/synthetic_head.h"

using namespace hairlod;

namespace {

constexpr double kRadius = 0.1;

TriMesh sphere(double keep_above_y = -2) {
  TriMesh m;
  std::vector<Eigen::Vector3i> faces;
  geodesic_sphere(4, m.vertices, faces);  // 5120 faces, chord sag under 0.1 mm at 10 cm
  for (auto& v : m.vertices) v *= kRadius;
  for (const auto& f : faces) {
    const double y = (m.vertices[size_t(f[0])] + m.vertices[size_t(f[1])] + m.vertices[size_t(f[2])]).y() / 3;
    if (y > keep_above_y * kRadius) m.faces.push_back(f);
  }
  return m;
}

}  // namespace

TEST(SurfaceCrossings, ParityAgreesWithTheAnalyticSphereClosedOpenAndAsACap) {
  const TriMesh closed = sphere(), open = sphere(-0.6), cap = sphere(0.3);
  const SurfaceCrossings in_closed(closed), in_open(open), in_cap(cap);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  const Eigen::Vector3d centre(0.01, -0.02, 0.005);
  int tested = 0, inside = 0, under_cap = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double r = p.norm();
    if (std::abs(r - kRadius) < 0.001) continue;  // closer than the sag and its margin
    const bool in = r < kRadius;
    ++tested, inside += in;
    ASSERT_EQ(in_closed.beneath(p, centre), in) << p.transpose();
    // Open or a cap: the ray leaves away from the centre (an outside point's never enters the
    // convex sphere), so p is beneath iff it is inside and the ray leaves through the kept faces.
    const Eigen::Vector3d dir = (p - centre).normalized();
    const double b = p.dot(dir), c = p.squaredNorm() - kRadius * kRadius;
    const double exit_y = (p + (-b + std::sqrt(b * b - c)) * dir).y() / kRadius;  // where it leaves the sphere
    // Faces are kept by their centroids: the borders are jagged by an edge (6 % of the radius at level 4).
    if (!in || std::abs(exit_y + 0.6) > 0.08) {
      ASSERT_EQ(in_open.beneath(p, centre), in && exit_y > -0.6) << p.transpose();
    }
    if (!in || std::abs(exit_y - 0.3) > 0.08) {
      const bool beneath_cap = in && exit_y > 0.3;
      under_cap += beneath_cap;
      ASSERT_EQ(in_cap.beneath(p, centre), beneath_cap) << p.transpose();
    }
  }
  EXPECT_GT(tested, 19000);
  EXPECT_GT(inside, 2000);
  EXPECT_GT(under_cap, 300);
}

TEST(SurfaceCrossings, ARayThroughAVertexOrAlongAnEdgeIsTurnedNotMiscounted) {
  const TriMesh closed = sphere();
  const SurfaceCrossings crossings(closed);
  const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  // From the centre through vertex 0 (shared by five or six faces) and through an edge's midpoint (two faces).
  const Eigen::Vector3d v = closed.vertices[0];
  const Eigen::Vector3i f = closed.faces[0];
  const Eigen::Vector3d edge_mid = 0.5 * (closed.vertices[size_t(f[0])] + closed.vertices[size_t(f[1])]);
  for (const Eigen::Vector3d& target : {v, edge_mid}) {
    const Eigen::Vector3d inner = 0.5 * target, outer = 1.5 * target;
    // The exact edge signs let the straight ray meet exactly one of the faces around the point, or
    // several at one parameter (then ambiguous, -1): never none, never two as if it crossed twice.
    const int n = crossings.crossings(inner, inner + 10 * (target - inner));
    EXPECT_TRUE(n == 1 || n == -1) << n;
    EXPECT_TRUE(crossings.beneath(inner, centre));
    EXPECT_FALSE(crossings.beneath(outer, centre));
  }
}
