#include "sim/scene/grow_skeletons.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/error.h"
#include "core/seeded_rng.h"
#include "sim/scene/comb_field.h"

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

// Strand from `root` along the comb field to the equator, then hanging, as
// grow_skeletons.h says: the masses' positions.
std::vector<Eigen::Vector3d> combed_strand(const Eigen::Vector3d& root, const Eigen::Vector3d& normal,
                                           const RadialScalp& scalp, const CombField& field, const GrowParams& p,
                                           const HairRegion& look) {
  const double rest = look.length_m / (p.masses - 1);
  std::vector<Eigen::Vector3d> x(size_t(p.masses)), across(size_t(p.masses));
  Eigen::Vector3d at = root;
  bool hanging = false;
  for (int m = 0; m < p.masses; ++m) {
    x[size_t(m)] = at;
    const Eigen::Vector3d out = (at - field.centre).normalized();
    hanging = hanging || out.y() <= 0;
    Eigen::Vector3d d = hanging ? Eigen::Vector3d(0, -1, 0) : comb_direction(field, at);
    if (m == 0) d = (0.7 * normal + d).normalized();  // up off the scalp
    across[size_t(m)] = d.cross(out).norm() > 1e-9 ? Eigen::Vector3d(d.cross(out).normalized()) : out.unitOrthogonal();
    const double lift = 0.002 + 0.008 * m / std::max(1, p.masses - 1);
    const Eigen::Vector3d next = scalp.outside(at + rest * d, lift);
    at = at + rest * (next - at).normalized();
  }
  if (look.curl_amplitude_m > 0)
    for (int m = 1; m < p.masses; ++m) {
      const double s = m * rest, ramp = std::min(1.0, s / 0.03);
      x[size_t(m)] += look.curl_amplitude_m * ramp * std::sin(2 * M_PI * s / look.curl_period_m) * across[size_t(m)];
    }
  return x;
}

// The length and wave of the hair at `root`: its region's, else the hair's own.
HairRegion look_at(const GrowParams& p, const Eigen::Vector3d& root, const Eigen::Vector3d& centre) {
  const double azimuth = std::atan2(root.x() - centre.x(), root.z() - centre.z()) * 180 / M_PI;
  for (const HairRegion& r : p.regions)
    if (r.from_deg <= r.to_deg ? (azimuth >= r.from_deg && azimuth < r.to_deg)
                               : (azimuth >= r.from_deg || azimuth < r.to_deg))
      return r;
  return {-180, 180, p.length_m, p.curl_amplitude_m, p.curl_period_m};
}

}  // namespace

Eigen::Vector3d crown_whorl(const PackageRoots& roots, const Eigen::Vector3d& centre) {
  Eigen::Vector3d best = centre;
  double most = -1e300;
  for (const auto& r : roots.position)
    if (const double a = (r - centre).normalized().dot(kWhorlDirection); a > most) most = a, best = r;
  return best;
}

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
  const CombField field{layout.drape_centre, layout.whorl, p.parting_x_m};
  const bool combed = p.style == HairStyle::combed;
  // Rest lengths per segment where strands differ or wave.
  const bool per_segment = combed && (p.curl_amplitude_m > 0 || !p.regions.empty());
  if (per_segment) s.link_rest_m.reserve(size_t(p.strands) * size_t(p.masses));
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
      if (combed) {
        const std::vector<Eigen::Vector3d> x =
            combed_strand(root, n, scalp, field, p, look_at(p, root, layout.drape_centre));
        for (int m = 0; m < p.masses; ++m) {
          s.x.push_back(x[size_t(m)]);
          s.v.push_back(Eigen::Vector3d::Zero());
          if (per_segment) s.link_rest_m.push_back(m ? (x[size_t(m)] - x[size_t(m) - 1]).norm() : 0.0);
        }
        continue;
      }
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
  if (!s.link_rest_m.empty()) {
    double sum = 0;
    for (double l : s.link_rest_m) sum += l;
    s.rest_length_m = sum / double(s.strands() * (p.masses - 1));
  }
  return s;
}

}  // namespace hairlod
