#pragma once
// The head's skin among the pieces of a file. Character exports carry helper
// geometry beside the skin (eyeballs, teeth and tongue inside the head,
// eyelashes, a hair-proxy shell around the skull, clothing, joint-marker
// cubes); each is a separate connected piece once vertices are welded, and
// smaller than the skin. The skin is the piece of largest area; every other
// piece is left out and reported, with whether it sits inside the skin.
#include <string>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct LeftOutPiece {
  std::string parts;        // names of the file's groups/materials in it, comma-separated
  long long faces = 0;
  double area = 0;          // in the mesh's units squared
  double share_of_skin = 0; // its area over the skin's
  bool inside = false;      // most of its sampled vertices lie inside the skin (eyes, teeth, tongue)
};

struct SkinSelection {
  std::vector<int> skin_faces;        // faces of the skin, ascending
  std::vector<LeftOutPiece> left_out; // largest first
};

SkinSelection select_skin(const TriMesh& mesh);

// Faces whose group or material name matches one of the globs (fnmatch: *, ?, [...]).
std::vector<char> faces_matching_groups(const TriMesh& mesh, const std::vector<std::string>& globs);

}  // namespace hairlod
