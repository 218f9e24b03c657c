#include "scalp_tools/place_roots.h"

#include <Eigen/Geometry>
#include <cmath>
#include <queue>

#include "core/error.h"
#include "geometry/triangle_quality.h"
#include "geometry/vertex_normals.h"

namespace hairlod {
namespace {

using Bary = Eigen::Vector3d;

// Barycentric centroids of the leaves of `scheme` subdivision to `level`.
void leaves(Subdivision scheme, const Bary& a, const Bary& b, const Bary& c, int level, std::vector<Bary>& out) {
  if (level == 0) {
    out.push_back((a + b + c) / 3.0);
    return;
  }
  if (scheme == Subdivision::centroid) {
    const Bary g = (a + b + c) / 3.0;
    leaves(scheme, a, b, g, level - 1, out);
    leaves(scheme, b, c, g, level - 1, out);
    leaves(scheme, c, a, g, level - 1, out);
  } else {
    const Bary ab = (a + b) / 2.0, bc = (b + c) / 2.0, ca = (c + a) / 2.0;
    leaves(scheme, a, ab, ca, level - 1, out);
    leaves(scheme, ab, b, bc, level - 1, out);
    leaves(scheme, ca, bc, c, level - 1, out);
    leaves(scheme, ab, bc, ca, level - 1, out);
  }
}

// Level of each face (-1: no root) for the request.
std::vector<int> choose_levels(const TriMesh& scalp, const std::vector<char>& eligible, const RootParams& p) {
  const int k = p.scheme == Subdivision::centroid ? 3 : 4;
  const int nf = static_cast<int>(scalp.faces.size());
  std::vector<double> area(nf, 0.0);
  double total_area = 0;
  for (int f = 0; f < nf; ++f) {
    if (!eligible[f]) continue;
    area[f] = face_area(scalp, f);
    total_area += area[f];
  }
  std::vector<int> level(nf, -1);
  if (p.uniform_level) {
    const double n = std::count(eligible.begin(), eligible.end(), 1) * std::pow(k, *p.uniform_level);
    if (n > static_cast<double>(p.max_roots))
      throw Error("level " + std::to_string(*p.uniform_level) + " would make " + std::to_string(static_cast<long long>(n)) +
                  " roots, more than " + std::to_string(p.max_roots));
    for (int f = 0; f < nf; ++f) level[f] = eligible[f] ? *p.uniform_level : -1;
    return level;
  }
  const double wanted = p.count ? static_cast<double>(*p.count) : p.density_per_cm2 * total_area * 1e4;
  if (!(wanted >= 1)) throw Error("roots: the request makes no root (count or density too small)");
  if (wanted > static_cast<double>(p.max_roots))
    throw Error("roots: " + std::to_string(static_cast<long long>(wanted)) + " requested, more than the limit of " +
                std::to_string(p.max_roots) + " (lower --density or --roots)");
  const double rho = wanted / total_area;
  // Largest leaf area first: deepen it.
  using Item = std::pair<double, int>;
  std::priority_queue<Item> queue;
  double total = 0;
  for (int f = 0; f < nf; ++f) {
    if (!eligible[f] || area[f] <= 0) continue;
    const double share = area[f] * rho;
    if (share < 1) continue;  // too small for its own root: considered below
    level[f] = static_cast<int>(std::floor(std::log(share) / std::log(k) + 1e-9));
    total += std::pow(k, level[f]);
    queue.emplace(area[f] / std::pow(k, level[f]), f);
  }
  // Faces smaller than one root's share: largest first, one root each.
  std::vector<Item> small;
  for (int f = 0; f < nf; ++f)
    if (eligible[f] && area[f] > 0 && level[f] < 0) small.emplace_back(area[f], f);
  std::sort(small.rbegin(), small.rend());
  for (const auto& [a, f] : small) {
    if (total >= wanted) break;
    level[f] = 0;
    total += 1;
    queue.emplace(a, f);
  }
  while (total < wanted && !queue.empty()) {
    auto [leaf_area, f] = queue.top();
    queue.pop();
    total += std::pow(k, level[f]) * (k - 1);
    ++level[f];
    queue.emplace(leaf_area / k, f);
  }
  return level;
}

}  // namespace

const char* subdivision_name(Subdivision s) { return s == Subdivision::centroid ? "centroid" : "midpoint"; }

RootSet place_roots(const TriMesh& scalp, const RootParams& p) {
  const int nf = static_cast<int>(scalp.faces.size());
  std::vector<char> eligible(nf, 1);
  if (p.omit_below_y_m)
    for (int f = 0; f < nf; ++f) {
      const auto& t = scalp.faces[f];
      eligible[f] = (scalp.vertices[t[0]] + scalp.vertices[t[1]] + scalp.vertices[t[2]]).y() / 3 >= *p.omit_below_y_m;
    }
  const std::vector<int> level = choose_levels(scalp, eligible, p);
  const std::vector<Eigen::Vector3d> vn = vertex_normals(scalp);
  const Eigen::Vector3d down_back = Eigen::Vector3d(0, -1, -0.3).normalized();
  RootSet r;
  std::vector<Bary> bary;
  for (int f = 0; f < nf; ++f) {
    if (level[f] < 0) continue;
    bary.clear();
    leaves(p.scheme, Bary::UnitX(), Bary::UnitY(), Bary::UnitZ(), level[f], bary);
    const auto& t = scalp.faces[f];
    r.area_m2 += face_area(scalp, f);
    const Eigen::Vector3d face_n =
        (scalp.vertices[t[1]] - scalp.vertices[t[0]]).cross(scalp.vertices[t[2]] - scalp.vertices[t[0]]).normalized();
    for (const Bary& b : bary) {
      Eigen::Vector3d n = b[0] * vn[t[0]] + b[1] * vn[t[1]] + b[2] * vn[t[2]];
      n = n.norm() > 1e-12 ? n.normalized() : face_n;
      Eigen::Vector3d tan = down_back - down_back.dot(n) * n;
      if (tan.norm() < 1e-6) tan = Eigen::Vector3d::UnitZ().cross(n);
      tan.normalize();
      r.position.push_back(b[0] * scalp.vertices[t[0]] + b[1] * scalp.vertices[t[1]] + b[2] * scalp.vertices[t[2]]);
      r.normal.push_back(n);
      r.tangent.push_back(tan);
      r.face.push_back(f);
      r.barycentric.push_back(b);
      r.level.push_back(level[f]);
    }
  }
  return r;
}

}  // namespace hairlod
