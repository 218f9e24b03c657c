#include "scalp_tools/root_uniformity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scalp_tools/poisson_disk.h"

using namespace hairlod;

namespace {
constexpr double kSide = 1.0;
std::vector<Eigen::Vector3d> random_square(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, kSide);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), 0);
  return p;
}
}  // namespace

TEST(RootUniformity, HexagonalLatticeScoresAsALattice) {
  // Spacing s: density 2 / (sqrt(3) s^2); Clark-Evans of a hexagonal lattice is 2.149.
  std::vector<Eigen::Vector3d> p;
  const double s = 0.01;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) p.emplace_back(i * s + (j % 2) * s / 2, j * s * std::sqrt(3.0) / 2, 0);
  const double area = p.size() * std::sqrt(3.0) / 2 * s * s;
  const Uniformity u = uniformity(p, area);
  EXPECT_NEAR(u.nn_cv, 0.0, 1e-9);
  EXPECT_NEAR(u.min_dist_ratio, 1.0, 1e-9);
  EXPECT_NEAR(u.clark_evans, 2.149, 0.01);
}

TEST(RootUniformity, UniformRandomPointsScoreAsAPoissonProcess) {
  const Uniformity u = uniformity(random_square(20000, 11), kSide * kSide);
  EXPECT_NEAR(u.clark_evans, 1.0, 0.03);  // edge effects push it a little up
  EXPECT_NEAR(u.nn_cv, 0.52, 0.03);       // sqrt(4/pi - 1) = 0.523 for a planar Poisson process
}

TEST(RootUniformity, NearestNeighbourDistancesMatchBruteForce) {
  const auto p = random_square(800, 3);
  const auto d = nearest_neighbour_distances(p);
  for (size_t i = 0; i < p.size(); i += 7) {
    double best = 1e9;
    for (size_t j = 0; j < p.size(); ++j)
      if (j != i) best = std::min(best, (p[i] - p[j]).norm());
    ASSERT_DOUBLE_EQ(d[i], best);
  }
}

TEST(PoissonDisk, EliminationKeepsTheCountAndSpreadsThePoints) {
  const auto candidates = random_square(20000, 5);
  const auto kept = eliminate_to_poisson_disk(candidates, 4000, kSide * kSide);
  EXPECT_EQ(kept.size(), 4000u);
  const Uniformity u = uniformity(kept, kSide * kSide);
  EXPECT_GT(u.min_dist_ratio, 0.5);  // Yuksel 2015 reports ~0.7-0.8 of r_max in the plane
  EXPECT_LT(u.nn_cv, 0.15);
}
