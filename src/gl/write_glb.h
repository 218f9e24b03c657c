#pragma once
// glTF 2.0 binary (.glb) writer of GL primitives: one mesh and one node per
// primitive, one scene, a metallic-roughness material per primitive.
// Written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "gl/gl_buffers.h"

namespace hairlod {

std::string glb_bytes(const std::vector<GlPrimitive>& primitives, const std::string& generator = "hairlod");
void write_glb(const std::filesystem::path& path, const std::vector<GlPrimitive>& primitives);

}  // namespace hairlod
