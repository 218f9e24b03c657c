#pragma once
// The head frame of a mesh in any orientation and unit, from its shape alone:
//  1. The mirror-symmetry plane (faces are close to mirror-symmetric): the
//     best of many candidate planes, each refined by a pattern search on the
//     mirror misfit (reflected samples against the surface, point to plane).
//     Its normal is the left-right axis.
//  2. Up within that plane: along the shape's longest axis there (a neck,
//     shoulders or a body hang below a head, and a head alone is taller than
//     long), at the end whose top is rounded (not a neck cut, shoulders or
//     feet) and that puts the surface detail below the centre; then the
//     vertical axis of an ellipsoid fitted to the skull vault (the surface
//     within vault_depth * S of the top, S the skull cap's breadth as
//     head_landmarks.h measures it), iterated to a fixed point.
//  3. The face side: surface detail (dihedral angle x edge length, about the
//     integral of |curvature|, the same at any mesh resolution) sits in front
//     of and below the head's area centroid: nose, eyes, lips, chin and neck;
//     the back and top of the skull are smooth. The front is the side the
//     detail is on.
// Ambiguous evidence (a sphere, an egg, a shape with no mirror plane, no
// facial detail) throws Error naming the flags that give the frame instead.
#include <string>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct FrameEstimateParams {
  int samples = 1200;               // area-uniform points for the symmetry plane
  int coarse_directions = 300;      // candidate plane normals scored before refinement
  int coarse_samples = 400;         // points used to score them
  int refined_candidates = 4;       // best coarse planes refined (the 3 principal axes too)
  int refine_halvings = 6;          // pattern search on each plane: steps from 4 deg down to 0.06 deg
  double vault_depth = 0.65;        // skull vault fitted by the ellipsoid, in units of S below the top
  int vault_iterations = 30;        // damped: each moves the axis half-way to the fitted one
  double max_vault_change_deg = 0.5; // a start whose last step is larger did not converge and drops out
  double head_depth = 1.3;          // head region for the detail cue, in units of S below the top
  double max_flat_top_ratio = 0.8;  // head_landmarks.h: a top section ratio above this is flat
  // Refusals:
  double max_symmetry_misfit = 0.02;   // mean mirror gap over sqrt(area): above, no mirror plane
  double max_symmetry_ratio = 0.6;     // best plane's misfit over the best plane > 20 deg from it
  double min_detail_offset = 0.02;     // detail centroid's offset from the area centroid, in S
  double min_height = 1.4;             // the surface's extent below its top, in S (the chin is at ~1.5)
  double min_detail_margin = 0.15;     // the crown end's detail score over the other end's, relative
};

struct FrameEstimate {
  Eigen::Matrix3d head_from_file = Eigen::Matrix3d::Identity();  // rows: head X, Y (up), Z (front) in file axes
  double symmetry_misfit = 0;   // of the chosen plane
  double symmetry_ratio = 0;    // chosen plane's misfit over the next-best distinct plane's (0 best, 1 ambiguous)
  double detail_front = 0;      // detail centroid's offset from the area centroid, in S: front (+) and up (+)
  double detail_up = 0;
  double detail_margin = 0;     // relative lead of the chosen start's detail score
  double vault_change_deg = 0;  // last iteration's change of the vault axis (convergence)
  double confidence = 0;        // min(1 - symmetry_ratio, detail_margin), in [0, 1]
  std::string method;           // how it was found, in words
};

// `faces`: the faces that are the head's skin (all when empty); mesh in file coordinates, any unit.
FrameEstimate estimate_head_frame(const TriMesh& mesh, const std::vector<int>& faces = {},
                                  const FrameEstimateParams& params = {});

}  // namespace hairlod
