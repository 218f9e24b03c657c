#pragma once
// Stage 2: separate the scalp. Automatic: cut the isolated head along the
// hairline model's zero level set (hairline_model.h) and keep the piece that
// holds the crown: one patch with one smooth boundary loop. Overrides choose
// faces instead (a UV mask, a group or material name, a face list); the piece
// holding the crown of those faces is kept.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/hairline_model.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

struct ScalpOverride {
  std::optional<std::filesystem::path> mask;   // image in UV space: white (> 50%) = scalp
  std::optional<std::string> group;            // part name or material name from the file
  std::optional<std::filesystem::path> faces;  // text file of face indices (as inspect counts them)
};

struct ScalpPatch {
  TriMesh mesh;
  int boundary_loops = 0;
  std::string method;  // "hairline", "mask", "group" or "faces"
};

ScalpPatch separate_scalp(const TriMesh& head, const HeadLandmarks& landmarks, const HairlineParams& hairline);

// The input's own triangles whose centroid the hairline model calls scalp,
// uncut (what the paper selected by hand in 3ds Max).
std::vector<int> hairline_faces(const TriMesh& head, const HeadLandmarks& landmarks, const HairlineParams& hairline);

// Faces of `mesh` an override selects; throws Error naming the file or name.
std::vector<int> select_scalp_faces(const TriMesh& mesh, const ScalpOverride& choice);
// The crown's piece of the selected faces, with its boundary checked.
ScalpPatch scalp_from_faces(const TriMesh& mesh, const std::vector<int>& faces, std::string method);

}  // namespace hairlod
