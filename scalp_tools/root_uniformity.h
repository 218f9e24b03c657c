#pragma once
// How evenly a point set covers a surface of area A (Euclidean nearest
// neighbours; at root spacings the scalp is locally flat):
//   nn_cv          std / mean of nearest-neighbour distances (0 for a perfect lattice)
//   clark_evans    mean NN distance / (0.5 sqrt(A/N)): 1 for a Poisson process,
//                  2.15 for a hexagonal lattice, below 1 for clumping (Clark and Evans 1954)
//   min_dist_ratio smallest NN distance / hexagonal spacing sqrt(2A / (sqrt(3) N)):
//                  1 for a hexagonal lattice, 0 for stacked points
#include <vector>

#include <Eigen/Core>

namespace hairlod {

struct Uniformity {
  double nn_cv = 0, clark_evans = 0, min_dist_ratio = 0;
  double mean_nn_m = 0;
};

std::vector<double> nearest_neighbour_distances(const std::vector<Eigen::Vector3d>& points);
Uniformity uniformity(const std::vector<Eigen::Vector3d>& points, double area_m2);

}  // namespace hairlod
