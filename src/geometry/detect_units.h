#pragma once
// Infer a file's length unit from the head's own size: an adult head is
// about 15 cm broad (ear to ear, above the ears), so the unit that makes the
// measured breadth closest to that (in log scale) is the file's unit.
#include "geometry/head_frame.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

struct UnitDetectParams {
  double adult_head_breadth_m = 0.15;
  int slices = 400;  // horizontal cross-sections over the mesh's height
};

struct UnitGuess {
  LengthUnit unit = LengthUnit::m;
  double head_breadth = 0;       // in file units
  double head_breadth_m = 0;     // head_breadth in the chosen unit, in metres
  double misfit = 0;             // |log(head_breadth_m / adult breadth)|; > log 1.6 is doubtful
};

// Head breadth in file units: the widest cross-section within the skull cap,
// found from the top down. Mesh in head axes (+Y up, X left-right), any scale.
double estimate_head_breadth(const TriMesh& mesh, const UnitDetectParams& params = {});

UnitGuess detect_units(const TriMesh& mesh, const UnitDetectParams& params = {});

}  // namespace hairlod
