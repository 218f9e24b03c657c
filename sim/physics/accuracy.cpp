#include "sim/physics/accuracy.h"

#include <algorithm>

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
                                     int threads, std::vector<char>* beneath_out) const {
  FrameAccuracy a;
  a.max_stretch = max_stretch(s);
  a.p99_stretch = stretch_quantile(s, 0.99);
  a.energy_j = total_energy(s, p);
  const Eigen::Isometry3d head_from_world = pose.inverse();
  const long masses = long(s.x.size());
  std::vector<char> local;
  std::vector<char>& beneath = beneath_out ? *beneath_out : local;
  beneath.assign(size_t(masses), 0);
  parallel_ranges(threads, int(masses), 1024, [&](int first, int last) {
    for (int i = first; i < last; ++i)
      beneath[size_t(i)] = !s.is_root(size_t(i)) && crossings_->beneath(head_from_world * s.x[size_t(i)], centre_);
  });
  for (int i = 0; i < masses; ++i)
    if (beneath[size_t(i)] && a.beneath++ < kListedBeneath) a.beneath_masses.push_back(i);
  if (tolerance_m_ > 0) {
    StrandSet set;
    set.masses_per_strand = s.masses_per_strand;
    set.positions = s.x;
    a.pairs_under_tolerance =
        int(close_pairs(set, counted_under_m(), BroadPhase::uniform_grid, nullptr, threads).size());
  }
  return a;
}

RootPairs AccuracyProbe::root_pairs(const HairState& s) const {
  RootPairs r;
  if (!(tolerance_m_ > 0)) return r;
  StrandSet roots;  // each root a strand of one mass
  roots.masses_per_strand = 1;
  for (size_t i = 0; i < s.x.size(); i += size_t(s.masses_per_strand)) roots.positions.push_back(s.x[i]);
  const std::vector<ClosePair> pairs = close_pairs(roots, counted_under_m(), BroadPhase::uniform_grid);
  r.under_tolerance = int(pairs.size());
  for (const ClosePair& p : pairs)
    r.closest_m = std::min(r.closest_m, (roots.positions[size_t(p.i)] - roots.positions[size_t(p.j)]).norm());
  return r;
}

int AccuracyProbe::crossings(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return crossings_->crossings(a, b);
}

FrameAccuracy AccuracyTrack::measure(const HairState& s, const Eigen::Isometry3d& pose, const HairPhysics& p,
                                     int threads) {
  FrameAccuracy a = probe_.measure(s, pose, p, threads, &beneath_);
  const Eigen::Isometry3d head_from_world = pose.inverse();
  const size_t masses = s.x.size();
  if (last_x_.size() == masses)
    for (size_t i = 0; i < masses; ++i) {
      if (!beneath_[i] || last_beneath_[i]) continue;
      const int c = probe_.crossings(last_head_from_world_ * last_x_[i].cast<double>(), head_from_world * s.x[i]);
      if (c >= 0 && c % 2 == 0) ++a.entered_around;
      else if (beneath_[i - 1]) ++a.entered_after_parent;  // i is not a root; a root is never beneath
      else ++a.entered_through;
    }
  positions_as_float(s, last_x_);
  last_head_from_world_ = head_from_world;
  last_beneath_.swap(beneath_);
  return a;
}

}  // namespace hairlod
