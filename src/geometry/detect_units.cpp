#include "geometry/detect_units.h"

#include <algorithm>
#include <cmath>

#include "geometry/cross_sections.h"

namespace hairlod {

// The skull cap's fixed point d* (head_landmarks.h) comes a little early on
// a skull taller than broad, so the breadth is the widest section between
// the top and 2 d*: that reaches ear level on a head and stays above the
// shoulders of a bust or a body.
double estimate_head_breadth(const TriMesh& mesh, const UnitDetectParams& params) {
  const SectionProfile prof = section_profile(mesh, params.slices);
  int fixed = cap_fixed_point(prof);
  if (fixed < 0) fixed = params.slices;
  double breadth = 0;
  for (int i = 1; i <= std::min(params.slices, 2 * fixed); ++i) breadth = std::max(breadth, prof.at[i].width());
  return breadth;
}

UnitGuess detect_units(const TriMesh& mesh, const UnitDetectParams& params) {
  UnitGuess g;
  g.head_breadth = estimate_head_breadth(mesh, params);
  g.misfit = 1e300;
  for (LengthUnit u : kAllUnits) {
    const double metres = g.head_breadth * metres_per_unit(u);
    const double misfit = std::abs(std::log(metres / params.adult_head_breadth_m));
    if (misfit < g.misfit) {
      g.misfit = misfit;
      g.unit = u;
      g.head_breadth_m = metres;
    }
  }
  return g;
}

}  // namespace hairlod
