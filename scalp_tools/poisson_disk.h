#pragma once
// Poisson-disk baseline: weighted sample elimination (Yuksel 2015, "Sample
// Elimination for Generating Poisson Disk Sample Sets"). From M candidates
// (uniform random on the surface), repeatedly remove the one with the largest
// weight sum_j (1 - d_ij / (2 r_max))^8 over neighbours within 2 r_max, until
// `count` remain; r_max = sqrt(A / (2 sqrt(3) N)) is the hexagonal-packing radius.
#include <Eigen/Core>
#include <vector>

namespace hairlod {

std::vector<Eigen::Vector3d> eliminate_to_poisson_disk(const std::vector<Eigen::Vector3d>& candidates, long long count,
                                                       double area_m2);

}  // namespace hairlod
