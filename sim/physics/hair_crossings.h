#pragma once
// Hair-hair continuous contact: no segment of a strand passes through a
// segment of another strand during a substep, however fast they move.
// Every mass moves on a line from its substep start (`start`) to where the
// step left it (s.x); segment pairs of different strands whose boxes share a
// cell of a uniform grid go through edge-edge CCD (collision/ccd.h: no false
// negatives). A strand in a pair that meets is carried: set to its start
// shape moved by the head's motion over the substep (head_step = pose1
// pose0^-1, which puts its root exactly where the head did), with the head's
// velocity there; the pairs of the carried strands are tested again, until
// none meets. Two carried strands cannot meet (every point of both moves by
// one affine map, invertible for a turn under 180 degrees), so each round
// carries at least one more strand and the rounds end. A carried strand keeps
// its lengths exactly and is outside the head where its start was; what it
// loses is its own motion for that substep (an inelastic, sticky contact).
#include <vector>

#include "sim/physics/hair_state.h"

namespace hairlod {

struct CrossingStats {
  int candidates = 0;  // segment pairs whose swept boxes overlap, summed over the rounds
  int contacts = 0;    // of them, meeting within the substep (first round)
  int rounds = 0;      // CCD rounds run
  int stopped = 0;     // strands carried
  int left = 0;        // pairs meeting after the last round (0 unless rounding defeats the argument above)
};

// start: every mass's position at the substep's start (as s.x is laid out).
CrossingStats prevent_crossings(HairState& s, const std::vector<Eigen::Vector3d>& start,
                                const Eigen::Isometry3d& head_step, double dt);

}  // namespace hairlod
