#pragma once
// The raw GL export (write_gl_raw.h) read back: a layout JSON and the .bin it
// names beside it, into the same GL primitives as read_glb. A package written
// with --format gl alone is read through this.
#include <filesystem>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gl/gl_buffers.h"

namespace hairlod {

// Throws Error naming `file` for a layout that is not the writer's: a mode
// that is not GL_POINTS/LINES/LINE_STRIP/TRIANGLES, a stride or offset that
// is not whole floats or leaves the vertex, a buffer range outside the .bin,
// a count that is not the range's, an index not below the vertex count.
std::vector<GlPrimitive> parse_gl_raw(const nlohmann::json& layout, std::string_view bin, const std::filesystem::path& file);

// LAYOUT's "bin" must be a file name in LAYOUT's own folder (no path).
std::vector<GlPrimitive> read_gl_raw(const std::filesystem::path& layout);

}  // namespace hairlod
