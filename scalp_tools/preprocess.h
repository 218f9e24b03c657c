#pragma once
// The scalp pipeline in one place: import -> landmarks -> isolate head ->
// separate scalp -> remesh -> roots. Each stage is a plain function of the
// previous one's output; this chain is the only place they meet.
#include <functional>
#include <map>
#include <string>

#include "geometry/head_landmarks.h"
#include "geometry/mesh_topology.h"
#include "geometry/triangle_quality.h"
#include "io/import_mesh.h"
#include "scalp_tools/gate.h"
#include "scalp_tools/cgal/remesh_scalp.h"
#include "scalp_tools/isolate_head.h"
#include "scalp_tools/place_roots.h"
#include "scalp_tools/root_uniformity.h"
#include "scalp_tools/separate_scalp.h"

namespace hairlod {

struct PreprocessRequest {
  ImportRequest import;
  IsolateParams isolate;
  HairlineParams hairline;
  ScalpOverride scalp_override;
  RemeshParams remesh;
  RootParams roots;
  bool remesh_enabled = true;          // false: roots on the separated input triangles
  std::optional<double> omit_hidden_depth;  // in units of S below the crown; roots below go (the paper's trick)
};

struct TriangleQuality {
  Summary min_angle_deg, radius_ratio;
};

struct PreprocessResult {
  ImportResult imported;
  HeadLandmarks landmarks;
  IsolatedHead isolated;    // of the skin only; source_face indexes imported.mesh
  TriMesh input_scalp;      // the input's own scalp triangles (whole faces), for input quality
  ScalpPatch separated;     // before remeshing
  RemeshResult remeshed;    // mesh == separated.mesh when remeshing is off
  RootSet roots;
  TriangleQuality input_quality, scalp_quality;
  Uniformity root_uniformity;
  double scalp_area_m2 = 0;
  std::vector<Gate> gates;  // plausibility.h: every gate, passed or not
  std::vector<std::pair<std::string, double>> timings_s;  // per stage, in order
};

// progress(stage, seconds) is called after each stage.
using Progress = std::function<void(const std::string& stage, double seconds)>;

PreprocessResult preprocess(const PreprocessRequest& request, const Progress& progress = {});

}  // namespace hairlod
