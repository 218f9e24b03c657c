// Beneath a surface or not, by the parity of a ray's crossings
// (collision/surface_crossings.h), against analytic answers: a closed
// geodesic sphere (inside iff |p| < r), the same sphere open below (a neck),
// and its cap alone (a scalp: beneath iff in the sphere under the cap),
// with points far from the surface by more than the chord sag so the mesh
// and the sphere agree; and rays aimed exactly through a vertex and along
// an edge, where the parity is ambiguous and the ray must be turned.
#include "collision/surface_crossings.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "geometry/closest_on_triangle.h"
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

// With the default cells (the mean edge, 6 % of the radius), cells of a quarter of it and three
// times it: the grid only chooses which faces a ray tests, never the answer.
TEST(SurfaceCrossings, ParityAgreesWithTheAnalyticSphereClosedOpenAndAsACap) {
  const TriMesh closed = sphere(), open = sphere(-0.6), cap = sphere(0.3);
  for (const double cell_m : {0.0, 0.0015, 0.018}) {
    SCOPED_TRACE(cell_m);
    const SurfaceCrossings in_closed(closed, cell_m), in_open(open, cell_m), in_cap(cap, cell_m);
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

// Beside an open border, under the plane of a border face: a ray from a centre out to the side
// leaves through the patch (an odd count), but the point is beyond the patch's edge, not beneath it.
// Found on Table 1's scalp, where a mass hanging 3 mm below a root at the forehead's hairline was
// counted beneath it. A point under the patch's inside, as near its border, stays beneath; so does
// one beyond the border by more than a face (the ray decides there, as the sphere test above checks).
TEST(SurfaceCrossings, APointBesideAnOpenBorderUnderItsPlaneIsNotBeneath) {
  TriMesh square;
  square.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.faces = {{0, 1, 2}, {0, 2, 3}};
  const SurfaceCrossings s(square);
  const Eigen::Vector3d centre(2, 0.5, -1);
  const Eigen::Vector3d beside(1.002, 0.5, -0.005), under(0.99, 0.5, -0.005);
  ASSERT_EQ(s.crossings(beside, beside + 10 * (beside - centre).normalized()), 1);  // the parity alone says beneath
  EXPECT_TRUE(s.beside_border(beside));
  EXPECT_FALSE(s.beneath(beside, centre));
  EXPECT_FALSE(s.beside_border(under));
  EXPECT_TRUE(s.beneath(under, centre));
  const Eigen::Vector3d far_centre(4, 0.5, -3), far_beyond(2.25, 0.5, -1.5);  // 1.95 from the edge; diagonal 1.41
  ASSERT_EQ(s.crossings(far_beyond, far_beyond + 10 * (far_beyond - far_centre).normalized()), 1);
  EXPECT_FALSE(s.beside_border(far_beyond));
  EXPECT_TRUE(s.beneath(far_beyond, far_centre));
  // Closed, the same square's border is gone: a cube's bottom face under the square's point.
  TriMesh cube;
  cube.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1}};
  cube.faces = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}, {0, 4, 5}, {0, 5, 1}, {1, 5, 6}, {1, 6, 2},
                {2, 6, 7}, {2, 7, 3}, {3, 7, 4}, {3, 4, 0}};
  EXPECT_FALSE(SurfaceCrossings(cube).beside_border(beside));
}

// beside_border against every face tried in turn, on points deep inside, near and far outside the
// open sphere and the cap (its search stops at the longest border face's edge: a mass deep in the
// head used to widen the search to the whole head, 105 ms a frame for 2 340 masses inside).
TEST(SurfaceCrossings, BesideBorderIsTheBruteForceAnswer) {
  for (const auto& [m, cell_m] : {std::pair{sphere(-0.6), 0.0}, std::pair{sphere(0.3), 0.0}, std::pair{sphere(0.3), 0.001}}) {
    const SurfaceCrossings s(m, cell_m);  // 1 mm cells: the search widens several times before its bound
    std::vector<char> border(m.faces.size(), 0);
    std::map<std::pair<int, int>, int> uses;
    for (const auto& f : m.faces)
      for (int k = 0; k < 3; ++k) ++uses[std::minmax(f[k], f[(k + 1) % 3])];
    std::set<int> border_vertices;
    for (const auto& f : m.faces)
      for (int k = 0; k < 3; ++k)
        if (uses[std::minmax(f[k], f[(k + 1) % 3])] == 1) border_vertices.insert(f[k]), border_vertices.insert(f[(k + 1) % 3]);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    const std::vector<int> rim(border_vertices.begin(), border_vertices.end());
    int beside = 0;
    for (int n = 0; n < 4000; ++n) {
      // Half anywhere in the box, half within 2 cm of a border vertex.
      const Eigen::Vector3d p = n % 2 ? Eigen::Vector3d(u(rng), u(rng), u(rng))
                                      : Eigen::Vector3d(m.vertices[size_t(rim[size_t(rng()) % rim.size()])] +
                                                        0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
      // The verdict of each face nearest p (several tie at a shared vertex, each with its own longest
      // edge; the class takes the first it finds): compared only where they agree.
      std::vector<std::pair<double, bool>> verdicts;  // distance, beside by this face
      double best = INFINITY;
      for (const auto& f : m.faces) {
        const Eigen::Vector3d &a = m.vertices[size_t(f[0])], &b = m.vertices[size_t(f[1])], &c = m.vertices[size_t(f[2])];
        const Closest q = closest_on_triangle(p, a, b, c);
        const double d = (q.point - p).norm();
        bool on_border = false;
        if (q.feature < kEdge) on_border = border_vertices.count(f[q.feature]) > 0;
        else if (q.feature < kFace) on_border = uses[std::minmax(f[q.feature - kEdge], f[(q.feature - kEdge + 1) % 3])] == 1;
        verdicts.push_back({d, on_border && d <= std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()})});
        best = std::min(best, d);
      }
      int yes = 0, tied = 0;
      for (const auto& [d, v] : verdicts)
        if (d <= best + 1e-12) ++tied, yes += v;
      if (yes != 0 && yes != tied) continue;
      const bool expected = yes > 0;
      beside += expected;
      ASSERT_EQ(s.beside_border(p), expected) << p.transpose() << " at " << best;
    }
    EXPECT_GT(beside, 100);
  }
}
