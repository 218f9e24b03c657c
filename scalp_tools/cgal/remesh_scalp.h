#pragma once
// Stage 3: remesh the scalp toward well-proportioned triangles (CGAL
// isotropic remeshing, Botsch and Kobbelt 2004: split, collapse, flip,
// tangential relaxation, projection onto the input), border vertices kept on
// the input's boundary; then CGAL's angle-based smoothing of the interior,
// collapse of border edges under half the target (collapse_short_border_edges.h)
// and edge flips where they raise the smaller angle (flip_to_improve_angles.h).
#include <optional>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct RemeshParams {
  double target_edge_m = 0.0035;  // Hausdorff under 0.5 mm on the scan, human.zae and the synthetic head (measured)
  std::optional<long long> target_faces;  // overrides target_edge_m: edge of an equilateral triangle of area A / N
  int iterations = 5;
  int relaxation_steps = 3;
  int angle_smoothing_iterations = 3;  // 0 disables
  // Border vertices where the boundary turns more than this (over an edge's
  // length) are kept: collapsing one cut the corner where the sideburn turns
  // up over an ear by 1.3 mm on the scan.
  double corner_turn_deg = 35;
};

inline constexpr double kHausdorffErrorBound_m = 1e-5;

struct RemeshResult {
  TriMesh mesh;
  double target_edge_m = 0;
  double hausdorff_m = 0;  // symmetric, remeshed vs input scalp (CGAL bounded-error, within kHausdorffErrorBound_m)
  long long border_collapses = 0;
  long long flips = 0;
};

RemeshResult remesh_scalp(const TriMesh& scalp, const RemeshParams& params = {});

// Symmetric Hausdorff distance between two triangle meshes within
// kHausdorffErrorBound_m: CGAL's bounded-error algorithm, split into spatial
// parts on all cores (what remesh_scalp reports) ...
double symmetric_hausdorff(const TriMesh& a, const TriMesh& b);
// ... and CGAL's public sequential call, the baseline it is checked against.
double symmetric_hausdorff_cgal(const TriMesh& a, const TriMesh& b);

}  // namespace hairlod
