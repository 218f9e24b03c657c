#pragma once
// Checks made before a file reaches assimp: existence, emptiness, and
// declared element counts that the file's size cannot hold (a hostile OFF
// or PLY header makes assimp allocate hundreds of GB or hang).
#include <filesystem>
#include <string>
#include <vector>

namespace hairlod {

// Throws Error for a file that must not be parsed; returns warnings.
std::vector<std::string> precheck_mesh_file(const std::filesystem::path& path);

// Whether the file's last byte is a newline (text formats cut short end mid-line).
bool ends_with_newline(const std::filesystem::path& path);

}  // namespace hairlod
