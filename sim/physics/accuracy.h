#pragma once
// How right a frame is, beside how fast: the figures every run reports per
// frame (frames.json) and at its end.
//   max_stretch, p99_stretch  |x_{i+1} - x_i| / L - 1 over every segment
//                             (its absolute value: a squashed segment counts)
//   beneath                   non-root masses beneath the collision surface
//                             (collision/surface_crossings.h: the parity of
//                             a ray's crossings, seen from the head's centre);
//                             beneath_masses: the first kListedBeneath of them
//   entered_around, entered_after_parent, entered_through
//                             (AccuracyTrack, frame after frame) the masses
//                             beneath that were not at the last frame, by how
//                             they got there. Their straight path from where
//                             they were then to where they are (both in the
//                             head frame) crosses the surface an even number
//                             of times: around an open surface's border (hair
//                             that entered the head where there is no scalp,
//                             face, ears or nape, and reached under the scalp
//                             from inside). An odd number (or an edge or a
//                             vertex met): through it, after its parent when
//                             the parent is beneath too (the length pulled it
//                             in), else on its own (the collider let it in, or
//                             its path in the frame was not straight)
//   pairs_under_tolerance     mass pairs of different strands still closer
//                             than the hair-hair tolerance after the step
//                             (0.1 % slack for rounding: a pair pushed to the
//                             tolerance exactly is not counted)
//   energy_j                  kinetic + gravitational + spring energy
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "geometry/tri_mesh.h"
#include "sim/physics/hair_state.h"

namespace hairlod {

class SurfaceCrossings;

inline constexpr int kListedBeneath = 100;

struct FrameAccuracy {
  double max_stretch = 0, p99_stretch = 0;
  int beneath = 0;
  std::vector<int> beneath_masses;  // the first kListedBeneath, by index (strand * masses_per_strand + mass)
  int entered_around = 0, entered_after_parent = 0, entered_through = 0;
  int pairs_under_tolerance = 0;
  double energy_j = 0;
};

struct RootPairs {
  int under_tolerance = 0;
  double closest_m = std::numeric_limits<double>::infinity();
};

class AccuracyProbe {
 public:
  // surface: what the masses collide with, in the head frame; centre: a
  // point inside the head, head frame. hair_tolerance_m <= 0: pairs not counted.
  AccuracyProbe(const TriMesh& surface, const Eigen::Vector3d& centre, double hair_tolerance_m);
  ~AccuracyProbe();
  AccuracyProbe(AccuracyProbe&&) noexcept;

  // pose: the head's (head -> world) at the frame. beneath (when given):
  // per mass, 1 when it is beneath the surface.
  FrameAccuracy measure(const HairState& s, const Eigen::Isometry3d& pose, const HairPhysics& p, int threads = 1,
                        std::vector<char>* beneath = nullptr) const;

  // The pairs of roots of different strands under the tolerance, as measure
  // counts them, and the closest pair's distance (infinity when none).
  // Roots move only with the head, so these pairs are among every frame's
  // pairs_under_tolerance, and no contact response can part them.
  RootPairs root_pairs(const HairState& s) const;

  // The surface's faces the segment a -> b (head frame) crosses, -1 when it
  // meets an edge or a vertex (SurfaceCrossings::crossings).
  int crossings(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

 private:
  std::unique_ptr<SurfaceCrossings> crossings_;
  Eigen::Vector3d centre_;
  double tolerance_m_;
  // What a pair must be under to count: the tolerance less 0.1 % for rounding.
  double counted_under_m() const { return tolerance_m_ * (1 - 1e-3); }
};

// A run's frames measured one after another: each frame's figures, and the
// masses newly beneath the surface told by how they got there
// (FrameAccuracy::entered_*; none at the first frame).
class AccuracyTrack {
 public:
  explicit AccuracyTrack(AccuracyProbe probe) : probe_(std::move(probe)) {}
  FrameAccuracy measure(const HairState& s, const Eigen::Isometry3d& pose, const HairPhysics& p, int threads = 1);
  const AccuracyProbe& probe() const { return probe_; }

 private:
  AccuracyProbe probe_;
  std::vector<char> beneath_, last_beneath_;
  std::vector<Eigen::Vector3f> last_x_;  // every mass at the last frame, world frame
  Eigen::Isometry3d last_head_from_world_ = Eigen::Isometry3d::Identity();
};

}  // namespace hairlod
