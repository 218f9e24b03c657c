#pragma once
// A run that blows up is stopped, not written: after every frame the worst
// link is found (a position that is not finite counts as infinitely
// stretched), and a link longer than kBlowUpStretch times its rest length
// stops the run there, naming the frame, strand and mass and the likely
// cause. Real hair stretches under 1 %; every integrator here keeps its
// links within a few per cent while stable, so three times the rest length
// is the start of a blow-up, frames before positions overflow to NaN.
#include <optional>
#include <string>

#include "sim/physics/hair_state.h"
#include "sim/scene/scene.h"

namespace hairlod {

inline constexpr double kBlowUpStretch = 3.0;  // a link's length over its rest

struct BlowUp {
  int frame = 0, strand = 0, mass = 0;  // the link from mass - 1 to mass of the strand
  double stretch = 0;                   // its length over its rest; infinity when not finite
  std::string cause;                    // the likely cause, as a sentence (likely_blow_up_cause)
  std::string message() const;          // one line: where, how far, why
};

// The worst link of the state, or nullopt when every link is within kBlowUpStretch.
std::optional<BlowUp> find_blow_up(const HairState& s, int frame);

// The scene's step against the stability limits of its integrator: for the
// explicit integrators (paper, verlet) the spring limit dt < sqrt(m / k) (the
// stability study's map, results/stability/), k the stretch spring plus four
// times the bending spring; for all, the air friction's c dt / m against 2.
// Names the worst ratio and the substeps that would bring it under 1.
std::string likely_blow_up_cause(const Scene& scene, const HairState& s);

}  // namespace hairlod
