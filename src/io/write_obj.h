#pragma once
// Wavefront OBJ writer: one "g NAME" block per mesh part (no materials: an
// OBJ naming a material without its .mtl file makes readers warn), UVs when
// the mesh has them. Written atomically.
#include <filesystem>
#include <string>

#include "geometry/tri_mesh.h"

namespace hairlod {

std::string obj_text(const TriMesh& mesh, const std::string& header_comment = "");
void write_obj(const TriMesh& mesh, const std::filesystem::path& path,
               const std::string& header_comment = "");

}  // namespace hairlod
