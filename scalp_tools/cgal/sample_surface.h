#pragma once
// Baseline root sets for the uniformity study, at a given count:
//   random_surface_samples: uniform random points by area (CGAL
//     sample_triangle_mesh, random uniform sampling, seeded).
#include <Eigen/Core>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

std::vector<Eigen::Vector3d> random_surface_samples(const TriMesh& mesh, long long count, unsigned seed);

}  // namespace hairlod
