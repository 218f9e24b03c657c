#pragma once
// How right a frame is, beside how fast: the figures every run reports per
// frame (frames.json) and at its end.
//   max_stretch, p99_stretch  |x_{i+1} - x_i| / L - 1 over every segment
//                             (its absolute value: a squashed segment counts)
//   beneath                   non-root masses beneath the collision surface
//                             (collision/surface_crossings.h: the parity of
//                             a ray's crossings, seen from the head's centre)
//   pairs_under_tolerance     mass pairs of different strands still closer
//                             than the hair-hair tolerance after the step
//                             (0.1 % slack for rounding: a pair pushed to the
//                             tolerance exactly is not counted)
//   energy_j                  kinetic + gravitational + spring energy
#include <memory>

#include "geometry/tri_mesh.h"
#include "sim/physics/hair_state.h"

namespace hairlod {

class SurfaceCrossings;

struct FrameAccuracy {
  double max_stretch = 0, p99_stretch = 0;
  int beneath = 0;
  int pairs_under_tolerance = 0;
  double energy_j = 0;
};

class AccuracyProbe {
 public:
  // surface: what the masses collide with, in the head frame; centre: a
  // point inside the head, head frame. hair_tolerance_m <= 0: pairs not counted.
  AccuracyProbe(const TriMesh& surface, const Eigen::Vector3d& centre, double hair_tolerance_m);
  ~AccuracyProbe();
  AccuracyProbe(AccuracyProbe&&) noexcept;

  // pose: the head's (head -> world) at the frame.
  FrameAccuracy measure(const HairState& s, const Eigen::Isometry3d& pose, const HairPhysics& p, int threads = 1) const;

 private:
  std::unique_ptr<SurfaceCrossings> crossings_;
  Eigen::Vector3d centre_;
  double tolerance_m_;
};

}  // namespace hairlod
