#pragma once
// A face list (scalp_tools preprocess --scalp-face-list): face indices as
// `inspect` counts them, separated by white space or commas, in any order,
// repeats allowed.
#include <filesystem>
#include <string_view>
#include <vector>

namespace hairlod {

// The distinct indices in ascending order. Throws Error naming the file for a
// token that is not a whole number, an index outside [0, face_count), or no index.
std::vector<int> parse_face_list(std::string_view text, int face_count, const std::filesystem::path& file);
std::vector<int> read_face_list(const std::filesystem::path& file, int face_count);

}  // namespace hairlod
