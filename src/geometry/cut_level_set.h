#pragma once
// Cut a mesh along the zero level set of a per-vertex scalar field and keep
// the part where it is positive. Edges that change sign are split where the
// linear interpolant is zero (one shared vertex per edge), so the cut is a
// closed polyline wherever the field is smooth. Face parts are kept; UVs are
// dropped.
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

// value: #V field values. A vertex whose field would cross zero within
// snap_fraction of an incident edge's length from it is put on the level set
// itself (its value taken as 0, its position kept), so the cut makes no
// slivers thinner than that fraction of an edge.
TriMesh cut_level_set(const TriMesh& mesh, std::vector<double> value, double snap_fraction = 0.2);

}  // namespace hairlod
