#include "sim/physics/accuracy.h"

#include <algorithm>
#include <cmath>

#include "collision/hair_broad_phase.h"
#include "collision/surface_crossings.h"
#include "sim/physics/forces.h"

namespace hairlod {

double stretch_quantile(const HairState& s, double q) {
  const size_t n = size_t(s.masses_per_strand);
  std::vector<double> e;
  e.reserve(s.x.size());
  for (size_t i = 0; i + 1 < s.x.size(); ++i)
    if ((i + 1) % n) e.push_back(std::abs((s.x[i + 1] - s.x[i]).norm() / s.rest_length_m - 1));
  if (e.empty()) return 0;
  const size_t k = std::min(e.size() - 1, size_t(std::floor(q * double(e.size() - 1))));
  std::nth_element(e.begin(), e.begin() + long(k), e.end());
  return e[k];
}

AccuracyProbe::AccuracyProbe(const TriMesh& surface, const Eigen::Vector3d& centre, double hair_tolerance_m)
    : crossings_(std::make_unique<SurfaceCrossings>(surface)), centre_(centre), tolerance_m_(hair_tolerance_m) {}
AccuracyProbe::~AccuracyProbe() = default;
AccuracyProbe::AccuracyProbe(AccuracyProbe&&) noexcept = default;

FrameAccuracy AccuracyProbe::measure(const HairState& s, const Eigen::Isometry3d& pose, const HairPhysics& p,
                                     int threads) const {
  FrameAccuracy a;
  a.max_stretch = max_stretch(s);
  a.p99_stretch = stretch_quantile(s, 0.99);
  a.energy_j = total_energy(s, p);
  const Eigen::Isometry3d head_from_world = pose.inverse();
  for (size_t i = 0; i < s.x.size(); ++i)
    if (!s.is_root(i) && crossings_->beneath(head_from_world * s.x[i], centre_)) ++a.beneath;
  if (tolerance_m_ > 0) {
    StrandSet set;
    set.masses_per_strand = s.masses_per_strand;
    set.positions = s.x;
    a.pairs_under_tolerance =
        int(close_pairs(set, tolerance_m_ * (1 - 1e-3), BroadPhase::uniform_grid, nullptr, threads).size());
  }
  return a;
}

}  // namespace hairlod
