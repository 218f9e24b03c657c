#pragma once
// Read a .glb we wrote back into GL primitives (the renderer draws only our
// own exported buffers). Each mesh's first primitive, float attributes.
#include <filesystem>
#include <vector>

#include "gl/gl_buffers.h"

namespace hairlod {

// Throws Error naming the file for a missing, corrupt or incomplete file.
std::vector<GlPrimitive> read_glb(const std::filesystem::path& path);

}  // namespace hairlod
