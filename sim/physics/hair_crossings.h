#pragma once
// Hair-hair continuous contact: no segment of a strand passes through a
// segment of another strand during a substep, however fast they move.
// Every mass moves on a line from its substep start (`start`) to where the
// step left it (s.x); segment pairs of different strands whose swept boxes
// share a cell of a uniform grid go through edge-edge CCD (collision/ccd.h:
// no false negatives). Each strand in a pair that meets is taken back along
// those lines, all its masses but the root by one fraction of their move
// (half the pair's earliest time of impact), and its velocities scaled by
// that fraction; the pairs are looked for again among the moved strands, up
// to kCrossingRounds times, after which a strand still meeting another is
// left at its start (its masses do not move this substep: a strand at rest
// cannot be passed through by one that is stopped as well). Roots are never
// moved: they go with the head. Taking a strand back along straight lines
// shortens its segments a little (the chord of a turn), never lengthens
// them; it does not test the scalp (a chord of two points outside may dip
// inside where the motion turns around the head).
#include <vector>

#include "sim/physics/hair_state.h"

namespace hairlod {

inline constexpr int kCrossingRounds = 4;

struct CrossingStats {
  int candidates = 0;  // segment pairs whose swept boxes overlap (first round)
  int contacts = 0;    // of them, meeting within the substep (first round)
  int rounds = 0;      // CCD rounds run
  int stopped = 0;     // strands left at their start
  int left = 0;        // pairs still meeting when the rounds ran out (only roots' motion can do that)
};

// start: every mass's position at the substep's start (as s.x is laid out).
CrossingStats prevent_crossings(HairState& s, const std::vector<Eigen::Vector3d>& start,
                                const Eigen::Isometry3d& head_step = Eigen::Isometry3d::Identity());

}  // namespace hairlod
