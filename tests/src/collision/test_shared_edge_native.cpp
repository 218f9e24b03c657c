// Built with -march=native (its own executable, tests/CMakeLists.txt): where
// the CPU has FMA, the compiler may contract a*b - c*d into fma(a, b, -c*d),
// which breaks segment_triangle.h's exactness argument (fl(xy - zw) =
// -fl(zw - xy)): a line through the edge two triangles share could then
// slip between them. hairlod_collision pins -ffp-contract=off for every
// source that includes it; this checks that the pin holds in a native build.
// Built with -ffp-contract=fast instead, the same 300 000 segments slipped
// through 1213 times on this project's machine (AMD EPYC, which has FMA);
// with the pin, 0.
#include <gtest/gtest.h>

#include <random>

#include "collision/segment_triangle.h"

using namespace hairlod;

TEST(SharedEdgeNative, ALineThroughTheEdgeTwoTrianglesShareHitsOneOfThem) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), along(0.05, 0.95);
  long long gaps = 0, trials = 0;
  for (int i = 0; i < 300000; ++i) {
    // Triangles (a, b, c) and (b, a, d), consistently oriented, sharing a-b,
    // at a scale and offset like a scalp's (metres, 0.1 m from the origin).
    const Eigen::Vector3d o(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
    const Eigen::Vector3d a = o + 0.004 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b = o + 0.004 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d side = (b - a).cross(Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
    const Eigen::Vector3d up = (b - a).cross(side).normalized();
    const Eigen::Vector3d c = 0.5 * (a + b) + 0.003 * side + 0.0005 * u(rng) * up;
    const Eigen::Vector3d d = 0.5 * (a + b) - 0.003 * side + 0.0005 * u(rng) * up;
    if ((b - a).cross(c - a).norm() == 0 || (a - b).cross(d - b).norm() == 0) continue;
    const TrianglePlanes t1 = triangle_planes(a, b, c), t2 = triangle_planes(b, a, d);
    // A segment through a point of the edge (as close to it as doubles get),
    // crossing both planes from well above to well below.
    const Eigen::Vector3d m = a + along(rng) * (b - a);
    const Eigen::Vector3d n = (t1.n + t2.n).normalized();
    const Eigen::Vector3d tilt = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p = m + 0.002 * (n + tilt), q = m - 0.002 * (n + tilt);
    ++trials;
    gaps += segment_triangle_contact(p, q, t1) < 0 && segment_triangle_contact(p, q, t2) < 0;
  }
  std::printf("%lld segments through shared edges, %lld slipped between the two triangles\n", trials, gaps);
  EXPECT_GT(trials, 290000);
  EXPECT_EQ(gaps, 0);
}
