// The block-banded Cholesky solve (sim/physics/block_band.h) against Eigen's
// dense solve of the same matrix.
#include "sim/physics/block_band.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

using namespace hairlod;

TEST(BlockBand, SolvesARandomBandedPositiveDefiniteSystemAsTheDenseSolveDoes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n : {1, 2, 3, 7, 79}) {
    // A = B B^T + I, B lower block-banded with one off-diagonal block: A has a band of two.
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(0, i - 1); j <= i; ++j)
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) B(3 * i + r, 3 * j + c) = u(rng);
    const Eigen::MatrixXd A = B * B.transpose() + Eigen::MatrixXd::Identity(3 * n, 3 * n);
    BlockBand band;
    band.reset(n);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(0, i - 2); j <= i; ++j) {
        band.add(i, j, A.block<3, 3>(3 * i, 3 * j));  // the lower blocks; add mirrors the off-diagonal ones
      }
    Eigen::VectorXd b(3 * n);
    for (int k = 0; k < 3 * n; ++k) b[k] = u(rng);
    const Eigen::VectorXd expected = A.ldlt().solve(b);
    Eigen::VectorXd x = b;
    ASSERT_TRUE(band.solve(x)) << n;
    EXPECT_LT((x - expected).norm(), 1e-10 * (1 + expected.norm())) << n;
    EXPECT_LT((A * x - b).norm(), 1e-10 * (1 + b.norm())) << n;
  }
}

TEST(BlockBand, RefusesAMatrixThatIsNotPositiveDefinite) {
  BlockBand band;
  band.reset(2);
  band.add(0, 0, Eigen::Matrix3d::Identity());
  band.add(1, 1, Eigen::Matrix3d::Identity());
  band.add(1, 0, 2 * Eigen::Matrix3d::Identity());  // [[1, 2], [2, 1]] per axis: eigenvalue -1
  Eigen::VectorXd b = Eigen::VectorXd::Ones(6);
  EXPECT_FALSE(band.solve(b));
}
