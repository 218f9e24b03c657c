#pragma once
// The raw GL export: every primitive's interleaved vertex buffer and index
// buffer in one .bin, and a JSON layout whose numbers go straight into
// glBufferData / glVertexAttribPointer / glDrawElements (offsets and sizes in
// bytes, GL enum values beside their names). Same buffers as the .glb.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "gl/gl_buffers.h"

namespace hairlod {

// Index buffers are 16-bit when every index fits, else 32-bit (both writers).
bool use_16_bit_indices(const GlPrimitive& p);

// Writes BIN and LAYOUT atomically; returns the layout.
nlohmann::json write_gl_raw(const std::filesystem::path& bin, const std::filesystem::path& layout,
                            const std::vector<GlPrimitive>& primitives);

}  // namespace hairlod
