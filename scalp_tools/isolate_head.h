#pragma once
// Stage 1: isolate the head. A bust or a full body is cut below the skull
// (faces entirely below crown - keep_depth * S go), and only the connected
// piece that holds the crown stays, so shoulders, arms and eyeballs play no part.
#include "geometry/hairline_model.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

struct IsolateParams {
  double keep_depth = 1.8;  // in units of the cap breadth S below the crown (~27 cm: the chin and neck)
};

struct IsolatedHead {
  TriMesh mesh;
  std::vector<int> source_face;  // input face of each kept face
  double cut_y_m = 0;
};

IsolatedHead isolate_head(const TriMesh& mesh, const HeadLandmarks& head, const IsolateParams& params = {});

}  // namespace hairlod
