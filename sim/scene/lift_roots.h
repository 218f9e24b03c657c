#pragma once
// Grown strands whose roots lie inside the collision surface, moved out onto
// it. A package's roots sit on its remeshed scalp, which cuts under the head
// between its vertices by a chord's sag: up to 4.5 mm for Table 1's 112
// faces (its manifest's Hausdorff distance; 3.9 mm at its roots). A root
// deeper inside the head than the skin starts its first segment's test
// inside (segment_start, sim/physics/scalp_contact.h), where a test finds
// nothing, so with collision.surface head the whole strand stayed inside the
// head: all of Table 1's 7 900 masses, beneath from the first frame. Each
// such strand moves out along its root's normal until the root is on the
// surface.
#include "sim/physics/hair_state.h"
#include "sim/physics/scalp_contact.h"

namespace hairlod {

// How far out along its normal a root's surface is looked for: over four
// times Table 1's sag. A root deeper than that stays (the run's referee then
// reports its strand beneath).
inline constexpr double kRootLiftReach_m = 0.02;

struct RootLift {
  int lifted = 0;      // strands moved out
  double max_m = 0;    // the longest move
};

// s in the head frame (its positions and roots), surface the collider in the
// head frame (answers at the identity pose; a discrete collider, which tests
// the root alone, finds only a root within its shell). Only roots deeper than
// the skin move; a surface met from the inside (its normal against the
// root's, e.g. an ear above the root) is not the root's.
RootLift lift_roots_onto(const ScalpContact& surface, HairState& s);

}  // namespace hairlod
