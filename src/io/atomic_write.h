#pragma once
// Outputs are written to a temporary name beside the target and renamed, so a
// failure never leaves a partial file.
#include <filesystem>
#include <string_view>

namespace hairlod {

// Throws Error naming the path when it cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace hairlod
