#pragma once
// One base skeleton per chosen root (the paper: ~80 masses per hair
// segment). Strands are taken from the package's roots by a seeded
// shuffle; each grows downhill along the scalp from its root (the tangent
// of steepest descent, lifted off the surface by the normal) and curls
// toward gravity along its length, so it starts draped over the head rather
// than sticking out. The simulator then lets it settle.
#include <cstdint>

#include "gl/read_package.h"
#include "sim/hair_state.h"

namespace hairlod {

struct GrowParams {
  int strands = 100;
  int masses = 80;
  double length_m = 0.25;
  double strand_mass_kg = 0.001;
  uint32_t seed = 1;
};

// In the head frame (the identity pose). Throws Error when the package has
// fewer roots than strands asked.
HairState grow_skeletons(const PackageRoots& roots, const GrowParams& params);

}  // namespace hairlod
