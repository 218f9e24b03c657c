#pragma once
// Load any mesh file assimp reads (OBJ, PLY, STL, FBX, DAE/ZAE, glTF, ...)
// into the head frame: triangulated, node transforms applied, welded by
// position, degenerate faces dropped, metres, +Y up, +Z front. UVs and the
// source's part (group/material) names ride along per face.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/estimate_head_frame.h"
#include "geometry/head_frame.h"
#include "geometry/select_skin.h"
#include "geometry/tri_mesh.h"

namespace hairlod {

// How the file's axes become the head frame.
enum class FrameSource {
  automatic,  // estimate_head_frame on the skin (the default)
  axes,       // `frame`: the file's up and front axes (--up, --front)
  matrix,     // `rotation` given whole (--frame-from)
};

struct ImportRequest {
  std::filesystem::path path;
  FrameSource frame_source = FrameSource::automatic;
  HeadFrame frame;                                         // with FrameSource::axes
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // with FrameSource::matrix: rows are head X, Y, Z in file axes
  std::optional<LengthUnit> units;                         // nullopt: infer from the head's size
  std::vector<std::string> exclude_groups;                 // globs over group/material names: faces dropped at once
  bool fall_back_to_file_axes = false;  // automatic: on ambiguity use the file's axes and warn (inspect), not fail
};

std::string frame_source_name(FrameSource source);  // "automatic", "axes", "matrix"

// How the head frame was found, for the manifest.
struct FrameReport {
  FrameSource source = FrameSource::automatic;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // head_from_file without the unit's scale
  std::optional<FrameEstimate> estimate;                   // with FrameSource::automatic
  std::string method;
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
  long long excluded_faces = 0;     // dropped by exclude_groups
  FrameReport frame;
  std::vector<std::string> warnings;
};

struct ImportResult {
  TriMesh mesh;         // every piece, in the head frame, metres
  SkinSelection skin;   // which piece is the head's skin; the others are helpers
  ImportReport report;
};

// Throws Error naming the file and the problem for anything that is not a
// usable surface: missing, empty, unsupported, malformed, hostile, no faces,
// non-finite coordinates; and, with the automatic frame, a shape whose
// orientation is ambiguous (the message names the flags to pass).
ImportResult import_mesh(const ImportRequest& request);

// Whether some assimp importer reads files with this path's extension.
bool mesh_extension_supported(const std::filesystem::path& path);

}  // namespace hairlod
