#include "io/read_face_list.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"

namespace hairlod {

std::vector<int> parse_face_list(std::string_view text, int face_count, const std::filesystem::path& file) {
  std::vector<int> faces;
  const auto separator = [](char c) { return c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; };
  size_t i = 0;
  while (i < text.size()) {
    if (separator(text[i])) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < text.size() && !separator(text[end])) ++end;
    const std::string_view token = text.substr(i, end - i);
    long long f = -1;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), f);
    const std::string shown(token.substr(0, 40));
    if (ec == std::errc::result_out_of_range)
      fail(file, "face " + shown + " out of range (the head has " + std::to_string(face_count) + ")");
    if (ec != std::errc() || ptr != token.data() + token.size()) fail(file, "not a face index: '" + shown + "'");
    if (f < 0 || f >= face_count)
      fail(file, "face " + shown + " out of range (the head has " + std::to_string(face_count) + ")");
    faces.push_back(static_cast<int>(f));
    i = end;
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  if (faces.empty()) fail(file, "face list is empty");
  return faces;
}

std::vector<int> read_face_list(const std::filesystem::path& file, int face_count) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open face list");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_face_list(text, face_count, file);
}

}  // namespace hairlod
