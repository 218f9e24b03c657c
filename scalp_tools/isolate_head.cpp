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
  // The piece holding the crown: the face with the highest vertex.
  int top_face = 0;
  double top = -1e300;
  for (int f = 0; f < static_cast<int>(upper.faces.size()); ++f)
    for (int k = 0; k < 3; ++k)
      if (upper.vertices[upper.faces[f][k]].y() > top) {
        top = upper.vertices[upper.faces[f][k]].y();
        top_face = f;
      }
  const std::vector<int> comp = face_components(upper);
  std::vector<int> keep;
  for (int f = 0; f < static_cast<int>(upper.faces.size()); ++f)
    if (comp[f] == comp[top_face]) {
      keep.push_back(f);
      out.source_face.push_back(above[f]);
    }
  out.mesh = submesh(upper, keep);
  return out;
}

}  // namespace hairlod
