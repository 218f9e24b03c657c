#include "sim/physics/accuracy.h"

#include <atomic>

#include "collision/hair_broad_phase.h"
#include "collision/surface_crossings.h"
#include "core/parallel_for.h"
#include "sim/physics/forces.h"

namespace hairlod {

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
  const long masses = long(s.x.size());
  std::atomic<int> beneath{0};
  parallel_ranges(threads, int(masses), 1024, [&](int first, int last) {
    int b = 0;
    for (int i = first; i < last; ++i)
      if (!s.is_root(size_t(i)) && crossings_->beneath(head_from_world * s.x[size_t(i)], centre_)) ++b;
    beneath += b;
  });
  a.beneath = beneath;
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
