#pragma once
// Symmetric positive definite systems in 3x3 blocks with a band of two:
// block (i, j) is nonzero only for |i - j| <= 2, as a strand's are (springs
// join masses i and i + 1, bending springs i and i + 2). Solved by block
// Cholesky, A = L L^T with L lower and in the same band, then two
// triangular solves: O(n) per strand, no pattern to analyse, no fill-in.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace hairlod {

class BlockBand {
 public:
  void reset(int blocks);  // n x n blocks, all zero
  int blocks() const { return int(lower_.size()); }
  // A(i, j) += a, and A(j, i) += a^T (|i - j| <= 2).
  void add(int i, int j, const Eigen::Matrix3d& a);
  // Solves A x = b, x in b's place; A becomes its factor. False when A is
  // not positive definite (b is then unspecified).
  bool solve(Eigen::VectorXd& b);

 private:
  Eigen::Matrix3d& at(int i, int j) { return lower_[size_t(i)][size_t(i - j)]; }  // j <= i <= j + 2
  std::vector<std::array<Eigen::Matrix3d, 3>> lower_;  // lower_[i][o] = A(i, i - o)
};

}  // namespace hairlod
