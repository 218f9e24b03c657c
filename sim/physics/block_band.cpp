#include "sim/physics/block_band.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>

namespace hairlod {

void BlockBand::reset(int blocks) {
  lower_.assign(size_t(blocks), {Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()});
}

void BlockBand::add(int i, int j, const Eigen::Matrix3d& a) {
  assert(std::abs(i - j) <= 2);
  if (i >= j) at(i, j) += a;
  else at(j, i) += a.transpose();
}

bool BlockBand::solve(Eigen::VectorXd& b) {
  const int n = blocks();
  for (int i = 0; i < n; ++i) {
    // L(i, j) = (A(i, j) - sum_k L(i, k) L(j, k)^T) L(j, j)^-T, farthest j first.
    for (int j = std::max(0, i - 2); j < i; ++j) {
      Eigen::Matrix3d s = at(i, j);
      for (int k = std::max(0, i - 2); k < j; ++k) s -= at(i, k) * at(j, k).transpose();
      at(i, j) = at(j, j).triangularView<Eigen::Lower>().solve(s.transpose()).transpose();
    }
    Eigen::Matrix3d d = at(i, i);
    for (int k = std::max(0, i - 2); k < i; ++k) d -= at(i, k) * at(i, k).transpose();
    const Eigen::LLT<Eigen::Matrix3d> llt(d);
    if (llt.info() != Eigen::Success) return false;
    at(i, i) = llt.matrixL();
  }
  for (int i = 0; i < n; ++i) {  // L y = b
    Eigen::Vector3d r = b.segment<3>(3 * i);
    for (int k = std::max(0, i - 2); k < i; ++k) r -= at(i, k) * b.segment<3>(3 * k);
    b.segment<3>(3 * i) = at(i, i).triangularView<Eigen::Lower>().solve(r);
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    Eigen::Vector3d r = b.segment<3>(3 * i);
    for (int k = i + 1; k <= std::min(n - 1, i + 2); ++k) r -= at(k, i).transpose() * b.segment<3>(3 * k);
    b.segment<3>(3 * i) = at(i, i).transpose().triangularView<Eigen::Upper>().solve(r);
  }
  return true;
}

}  // namespace hairlod
