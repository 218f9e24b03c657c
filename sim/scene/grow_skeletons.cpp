#include "sim/scene/grow_skeletons.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/error.h"
#include "core/seeded_rng.h"

namespace hairlod {

Eigen::Vector3d drape_centre(const TriMesh& scalp) {
  const Bounds3 b = bounds(scalp.vertices);
  Eigen::Vector3d c = 0.5 * (b.min + b.max);
  c.y() -= 0.4 * b.extent().y();
  return c;
}

namespace {

// The scalp as a radius per direction from the drape centre: the largest
// |root - centre| of the roots in each (polar, azimuth) bin, dilated by one
// bin so gaps between roots are covered; 0 where there is no scalp.
class RadialScalp {
 public:
  RadialScalp(const PackageRoots& roots, const Eigen::Vector3d& centre) : centre_(centre), r_(kPolar * kAzimuth, 0.0) {
    std::vector<double> raw(r_.size(), 0.0);
    for (const auto& x : roots.position) {
      const Eigen::Vector3d d = x - centre;
      double& bin = raw[size_t(index(d))];
      bin = std::max(bin, d.norm());
    }
    for (int i = 0; i < kPolar; ++i)
      for (int j = 0; j < kAzimuth; ++j)
        for (int di = -1; di <= 1; ++di)
          for (int dj = -1; dj <= 1; ++dj) {
            const int ii = std::clamp(i + di, 0, kPolar - 1), jj = (j + dj + kAzimuth) % kAzimuth;
            r_[size_t(i * kAzimuth + j)] = std::max(r_[size_t(i * kAzimuth + j)], raw[size_t(ii * kAzimuth + jj)]);
          }
  }
  // x pushed out along its ray to the scalp's radius plus `lift` (unchanged where there is no scalp).
  Eigen::Vector3d outside(const Eigen::Vector3d& x, double lift) const {
    const Eigen::Vector3d d = x - centre_;
    const double r = r_[size_t(index(d))];
    return r > 0 && d.norm() < r + lift ? Eigen::Vector3d(centre_ + (r + lift) * d.normalized()) : x;
  }

 private:
  static constexpr int kPolar = 48, kAzimuth = 96;
  int index(const Eigen::Vector3d& d) const {
    const double polar = std::acos(std::clamp(d.y() / std::max(d.norm(), 1e-12), -1.0, 1.0));
    const double azimuth = std::atan2(d.z(), d.x()) + M_PI;
    const int i = std::min(kPolar - 1, int(polar / M_PI * kPolar));
    const int j = std::min(kAzimuth - 1, int(azimuth / (2 * M_PI) * kAzimuth));
    return i * kAzimuth + j;
  }
  Eigen::Vector3d centre_;
  std::vector<double> r_;
};

}  // namespace

HairState grow_skeletons(const PackageRoots& roots, const GrowParams& p, const GrowLayout& layout) {
  if (p.strands < 1 || p.masses < 2 || !(p.length_m > 0) || !(p.strand_mass_kg > 0) || layout.skeletons_per_root < 1 ||
      layout.skeletons_per_root > 3)
    throw Error("grow: need strands >= 1, masses >= 2, positive length and mass, 1-3 skeletons per root");
  if (size_t(p.strands) > roots.size())
    throw Error("grow: " + std::to_string(p.strands) + " strands asked, the package has " +
                std::to_string(roots.size()) + " roots");
  std::vector<int> order(roots.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng = seeded_rng(p.seed);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(size_t(p.strands));
  std::sort(order.begin(), order.end());  // scalp order: neighbouring strands stay neighbours in memory

  HairState s;
  s.masses_per_strand = p.masses;
  s.rest_length_m = p.length_m / (p.masses - 1);
  s.mass_kg = p.strand_mass_kg / p.masses;
  const Eigen::Vector3d down(0, -1, 0);
  const RadialScalp scalp(roots, layout.drape_centre);
  for (int r : order) {
    const Eigen::Vector3d n = roots.normal[size_t(r)];
    Eigen::Vector3d t = down - down.dot(n) * n;  // steepest descent on the scalp
    if (t.norm() < 1e-6) t = n.unitOrthogonal();  // the crown: any tangent
    t.normalize();
    const Eigen::Vector3d side = n.cross(t);
    const Eigen::Vector3d offsets[3] = {side, -side, -t};  // left, right, behind
    for (int k = 0; k < layout.skeletons_per_root; ++k) {
      const double offset = layout.skeletons_per_root > 1 ? layout.cluster_offset_m : 0.0;
      const Eigen::Vector3d root = roots.position[size_t(r)] + offset * offsets[k];
      s.root_head.push_back(root);
      s.normal_head.push_back(n);
      // Downhill around the centre until the equator, then straight down,
      // kept 2 mm outside the scalp.
      Eigen::Vector3d x = root;
      for (int m = 0; m < p.masses; ++m) {
        s.x.push_back(x);
        s.v.push_back(Eigen::Vector3d::Zero());
        const Eigen::Vector3d out = (x - layout.drape_centre).normalized();
        Eigen::Vector3d d = down - down.dot(out) * out;
        if (out.y() <= 0) d = down;           // at or below the equator: hang
        else if (d.norm() < 1e-6) d = t;      // on the sphere's top: the root's downhill
        // Out of the scalp, then back to rest length from the previous mass.
        const Eigen::Vector3d next = scalp.outside(x + s.rest_length_m * d.normalized(), 0.002);
        x = x + s.rest_length_m * (next - x).normalized();
      }
    }
  }
  return s;
}

}  // namespace hairlod
