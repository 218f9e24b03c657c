#pragma once
// Weld vertices that share a position, drop faces that collapse, compact.
// assimp splits vertices at UV and normal seams; without welding a closed
// head reads as many open patches.
#include "geometry/tri_mesh.h"

namespace hairlod {

struct WeldParams {
  // Two vertices closer than this fraction of the bounding-box diagonal are
  // one. 1e-7 of a 0.3 m head is 30 nm: far below any scan's resolution and
  // far above float round-off of the coordinates a file stores.
  double tolerance_rel = 1e-7;
};

struct WeldResult {
  TriMesh mesh;
  long long merged_vertices = 0;     // input vertices that became another's duplicate
  long long unused_vertices = 0;     // dropped because no face referenced them
  long long degenerate_faces = 0;    // dropped: repeated vertex or zero height
};

WeldResult weld_vertices(const TriMesh& in, const WeldParams& params = {});

}  // namespace hairlod
