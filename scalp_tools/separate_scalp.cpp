#include "scalp_tools/separate_scalp.h"

#include <algorithm>
#include <set>

#include "core/error.h"
#include "geometry/cut_level_set.h"
#include "geometry/mesh_topology.h"
#include "io/read_face_list.h"
#include "io/read_image.h"

namespace hairlod {
namespace {

// The component holding the highest vertex, with one boundary loop required.
ScalpPatch crown_piece(const TriMesh& mesh, std::string method) {
  if (mesh.faces.empty()) throw Error("scalp: no face is on the scalp (" + method + ")");
  ScalpPatch patch;
  patch.mesh = submesh(mesh, top_component_faces(mesh));
  patch.method = std::move(method);
  const MeshTopology t = mesh_topology(patch.mesh);
  if (t.nonmanifold_edges > 0)
    throw Error("scalp: " + std::to_string(t.nonmanifold_edges) + " non-manifold edges (repair the head mesh)");
  patch.boundary_loops = static_cast<int>(boundary_loops(patch.mesh).size());
  if (patch.boundary_loops == 0) throw Error("scalp: covers the whole closed surface; the hairline found no edge");
  if (patch.boundary_loops > 1)
    throw Error("scalp: " + std::to_string(patch.boundary_loops) +
                " boundary loops, expected 1 (the head is open inside the scalp, or the selection has holes)");
  return patch;
}

}  // namespace

ScalpPatch separate_scalp(const TriMesh& head, const HeadLandmarks& landmarks, const HairlineParams& hairline) {
  std::vector<double> margin(head.vertices.size());
  for (size_t v = 0; v < head.vertices.size(); ++v) margin[v] = hairline_margin(hairline, landmarks, head.vertices[v]);
  return crown_piece(cut_level_set(head, margin), "hairline");
}

std::vector<int> hairline_faces(const TriMesh& head, const HeadLandmarks& landmarks, const HairlineParams& hairline) {
  std::vector<int> faces;
  for (int f = 0; f < static_cast<int>(head.faces.size()); ++f) {
    const auto& t = head.faces[f];
    const Eigen::Vector3d c = (head.vertices[t[0]] + head.vertices[t[1]] + head.vertices[t[2]]) / 3.0;
    if (hairline_margin(hairline, landmarks, c) > 0) faces.push_back(f);
  }
  return faces;
}

std::vector<int> select_scalp_faces(const TriMesh& mesh, const ScalpOverride& choice) {
  std::vector<int> faces;
  const int n = static_cast<int>(mesh.faces.size());
  if (choice.mask) {
    if (mesh.corner_uv.empty()) fail(*choice.mask, "mask needs texture coordinates, and the head has none");
    const GrayImage mask = read_gray_image(*choice.mask);
    if (mask.width < 16 || mask.height < 16)
      fail(*choice.mask, "mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                             "; it must be at least 16x16 pixels");
    for (int f = 0; f < n; ++f) {
      const Eigen::Vector2f uv = (mesh.corner_uv[3 * f] + mesh.corner_uv[3 * f + 1] + mesh.corner_uv[3 * f + 2]) / 3.f;
      if (mask.sample(uv.x(), uv.y()) > 0.5f) faces.push_back(f);
    }
  } else if (choice.group) {
    std::set<std::string> names;
    for (int f = 0; f < n && !mesh.face_part.empty(); ++f) {
      const MeshPart& p = mesh.parts[mesh.face_part[f]];
      if (p.name == *choice.group || p.material == *choice.group) faces.push_back(f);
    }
    if (faces.empty()) {
      std::string list;
      for (const auto& p : mesh.parts) {
        if (!p.name.empty()) names.insert(p.name);
        if (!p.material.empty()) names.insert(p.material);
      }
      for (const auto& s : names) list += (list.empty() ? "" : ", ") + s;
      throw Error("--scalp-group '" + *choice.group + "': no such group or material (the file has: " +
                  (list.empty() ? "none" : list) + ")");
    }
  } else if (choice.faces) {
    faces = read_face_list(*choice.faces, n);
  }
  return faces;
}

ScalpPatch scalp_from_faces(const TriMesh& mesh, const std::vector<int>& faces, std::string method) {
  return crown_piece(submesh(mesh, faces), std::move(method));
}

}  // namespace hairlod
