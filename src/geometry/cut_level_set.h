#pragma once
// Cut a mesh along the zero level set of a per-vertex scalar field and keep
// the part where it is positive. Edges that change sign are split where the
// linear interpolant is zero (one shared vertex per edge), so the cut is a
// closed polyline wherever the field is smooth. Face parts are kept; UVs are
// dropped.
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

// value: #V field values. Values within 1e-12 of zero count as positive.
// source_face (optional out): for each output face, the input face it came from.
TriMesh cut_level_set(const TriMesh& mesh, const std::vector<double>& value,
                      std::vector<int>* source_face = nullptr);

}  // namespace hairlod
