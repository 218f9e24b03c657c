#include "geometry/surface_samples.h"

#include <algorithm>
#include <random>

namespace hairlod {

SurfaceSamples sample_surface_uniform(const TriMesh& mesh, const std::vector<int>& faces, int count,
                                      std::uint32_t seed) {
  std::vector<int> chosen = faces;
  if (chosen.empty())
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) chosen.push_back(f);
  std::vector<double> cumulative(chosen.size());
  std::vector<Eigen::Vector3d> normals(chosen.size());
  double total = 0;
  for (size_t i = 0; i < chosen.size(); ++i) {
    const auto& t = mesh.faces[chosen[i]];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double a = 0.5 * n.norm();
    normals[i] = a > 0 ? Eigen::Vector3d(n / (2 * a)) : Eigen::Vector3d::Zero();
    cumulative[i] = total += a;
  }
  SurfaceSamples s;
  s.area = total;
  if (!(total > 0)) return s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < count; ++k) {
    const size_t i = std::min(chosen.size() - 1, static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(),
                                                                                       u(rng) * total) - cumulative.begin()));
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const auto& t = mesh.faces[chosen[i]];
    const Eigen::Vector3d& p0 = mesh.vertices[t[0]];
    s.point.push_back(p0 + a * (mesh.vertices[t[1]] - p0) + b * (mesh.vertices[t[2]] - p0));
    s.normal.push_back(normals[i]);
    s.face.push_back(chosen[i]);
  }
  return s;
}

}  // namespace hairlod
