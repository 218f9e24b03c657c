#pragma once
// Edge flips that raise the smallest angle: an interior edge shared by
// triangles (a, b, c) and (b, a, d) becomes (c, d) when the two new triangles'
// smallest angle is larger than the old ones' (Lawson's criterion, which on
// a plane converges to the Delaunay triangulation), the new triangles keep
// the old orientation, and (c, d) is not already an edge. Vertices never
// move, so the surface changes only by where the diagonals run.
#include "geometry/tri_mesh.h"

namespace hairlod {

struct FlipParams {
  double only_below_deg = 30;   // consider edges of triangles with a smaller angle than this
  double max_normal_turn_deg = 20;  // refuse flips across a crease sharper than this
  int max_passes = 10;
};

// Returns the number of flips made.
long long flip_to_improve_angles(TriMesh& mesh, const FlipParams& params = {});

}  // namespace hairlod
