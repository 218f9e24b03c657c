#include "sim/grow_skeletons.h"

#include <algorithm>
#include <numeric>
#include <random>

#include "core/error.h"

namespace hairlod {

HairState grow_skeletons(const PackageRoots& roots, const GrowParams& p) {
  if (p.strands < 1 || p.masses < 2 || !(p.length_m > 0) || !(p.strand_mass_kg > 0))
    throw Error("grow: need strands >= 1, masses >= 2, positive length and mass");
  if (size_t(p.strands) > roots.size())
    throw Error("grow: " + std::to_string(p.strands) + " strands asked, the package has " +
                std::to_string(roots.size()) + " roots");
  std::vector<int> order(roots.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(p.seed);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(size_t(p.strands));
  std::sort(order.begin(), order.end());  // scalp order: neighbouring strands stay neighbours in memory

  HairState s;
  s.masses_per_strand = p.masses;
  s.rest_length_m = p.length_m / (p.masses - 1);
  s.mass_kg = p.strand_mass_kg / p.masses;
  const Eigen::Vector3d down(0, -1, 0);
  for (int r : order) {
    const Eigen::Vector3d root = roots.position[size_t(r)], n = roots.normal[size_t(r)];
    Eigen::Vector3d t = down - down.dot(n) * n;  // steepest descent on the scalp
    if (t.norm() < 1e-6) t = n.unitOrthogonal();  // the crown: any tangent
    t.normalize();
    s.root_head.push_back(root);
    s.normal_head.push_back(n);
    Eigen::Vector3d x = root;
    for (int m = 0; m < p.masses; ++m) {
      s.x.push_back(x);
      s.v.push_back(Eigen::Vector3d::Zero());
      // Off the surface at first (0.3 n), then along the scalp, curling down.
      const double w = double(m) / (p.masses - 1);
      const Eigen::Vector3d d = (t + 0.3 * (1 - w) * n + 2.0 * w * down).normalized();
      x += s.rest_length_m * d;
    }
  }
  return s;
}

}  // namespace hairlod
