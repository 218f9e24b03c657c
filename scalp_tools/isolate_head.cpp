#include "scalp_tools/isolate_head.h"

#include <algorithm>

#include "core/error.h"
#include "geometry/mesh_topology.h"

namespace hairlod {

IsolatedHead isolate_head(const TriMesh& mesh, const HeadLandmarks& head, const IsolateParams& params) {
  IsolatedHead out;
  out.cut_y_m = head.crown.y() - params.keep_depth * head.cap_breadth_m;
  std::vector<int> above;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const auto& t = mesh.faces[f];
    if (std::max({mesh.vertices[t[0]].y(), mesh.vertices[t[1]].y(), mesh.vertices[t[2]].y()}) >= out.cut_y_m)
      above.push_back(f);
  }
  const TriMesh upper = submesh(mesh, above);
  const std::vector<int> keep = top_component_faces(upper);
  for (int f : keep) out.source_face.push_back(above[f]);
  out.mesh = submesh(upper, keep);
  return out;
}

}  // namespace hairlod
