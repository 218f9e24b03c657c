#pragma once
// Load any mesh file assimp reads (OBJ, PLY, STL, FBX, DAE/ZAE, glTF, ...)
// into the head frame: triangulated, node transforms applied, welded by
// position, degenerate faces dropped, metres, +Y up, +Z front. UVs and the
// source's part (group/material) names ride along per face.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/head_frame.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

struct ImportRequest {
  std::filesystem::path path;
  HeadFrame frame;                  // the file's up and front axes
  std::optional<LengthUnit> units;  // nullopt: infer from the head's size
};

struct ImportReport {
  LengthUnit units = LengthUnit::m;
  bool units_detected = false;      // true when inferred, false when given
  double head_breadth_m = 0;        // as measured for unit detection (0 when units were given)
  long long source_vertices = 0;    // as assimp delivered them (split at seams)
  long long source_faces = 0;       // triangles after triangulation
  long long merged_vertices = 0;
  long long degenerate_faces = 0;
  long long skipped_primitives = 0; // points and lines in the file
  bool has_uvs = false;             // some part has texture coordinates (corner_uv is empty otherwise)
  std::vector<std::string> warnings;
};

struct ImportResult {
  TriMesh mesh;
  ImportReport report;
};

// Throws Error naming the file and the problem for anything that is not a
// usable surface: missing, empty, unsupported, malformed, hostile, no faces,
// non-finite coordinates.
ImportResult import_mesh(const ImportRequest& request);

}  // namespace hairlod
