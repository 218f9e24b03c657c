#pragma once
// Triangle shape measures: the smallest interior angle (60 degrees for an
// equilateral triangle, 0 for a sliver) and the radius ratio 2r/R (inradius
// over circumradius, 1 for equilateral, 0 for degenerate).
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

double min_angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
double face_area(const TriMesh& mesh, int face);

std::vector<double> min_angles_deg(const TriMesh& mesh);
std::vector<double> radius_ratios(const TriMesh& mesh);
double surface_area(const TriMesh& mesh);

struct Summary {
  double min = 0, p5 = 0, median = 0, max = 0;
};
// Order statistics (nearest rank) of a non-empty list.
Summary summarize(std::vector<double> values);

}  // namespace hairlod
