#pragma once
// Collapse edges at the border much shorter than the target length.
// Remeshing with fixed border vertices (remesh_scalp.h) leaves a few ~1 mm
// edges beside 4 mm neighbours, each making a sliver (measured: 2-4 faces of
// 10k under 20 degrees on the scan and human.zae). A border edge (a, b)
// collapses into whichever endpoint leaves the more even border; an edge from
// an interior vertex to a border vertex collapses onto the border vertex. The
// vertex that stays is always one the mesh already had.
#include "geometry/tri_mesh.h"

namespace hairlod {

// Collapses such edges shorter than `min_length` where the link condition
// holds (a and b share only the apexes of their faces) and no face turns over. Returns the number of collapses; vertices are compacted.
long long collapse_short_border_edges(TriMesh& mesh, double min_length);

}  // namespace hairlod
