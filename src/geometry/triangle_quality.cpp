#include "geometry/triangle_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace hairlod {

double min_angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d* p[3] = {&a, &b, &c};
  double smallest = 180;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d u = *p[(k + 1) % 3] - *p[k], v = *p[(k + 2) % 3] - *p[k];
    smallest = std::min(smallest, std::atan2(u.cross(v).norm(), u.dot(v)) * 180 / std::numbers::pi);
  }
  return smallest;
}

double face_area(const TriMesh& mesh, int face) {
  const auto& f = mesh.faces[face];
  return 0.5 * (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]).norm();
}

std::vector<double> min_angles_deg(const TriMesh& mesh) {
  std::vector<double> out;
  out.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) out.push_back(min_angle_deg(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]));
  return out;
}

// 2r/R = 2 * (2A/P) / (abc / 4A) = 16 A^2 / (P a b c).
std::vector<double> radius_ratios(const TriMesh& mesh) {
  std::vector<double> out;
  out.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d &p = mesh.vertices[f[0]], &q = mesh.vertices[f[1]], &r = mesh.vertices[f[2]];
    const double a = (q - r).norm(), b = (r - p).norm(), c = (p - q).norm();
    const double area = 0.5 * (q - p).cross(r - p).norm();
    const double denom = (a + b + c) * a * b * c;
    out.push_back(denom > 0 ? 16 * area * area / denom : 0.0);
  }
  return out;
}

double surface_area(const TriMesh& mesh) {
  double a = 0;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) a += face_area(mesh, f);
  return a;
}

Summary summarize(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto rank = [&](double q) { return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))]; };
  s.min = v.front();
  s.p5 = rank(0.05);
  s.median = rank(0.5);
  s.max = v.back();
  return s;
}

}  // namespace hairlod
