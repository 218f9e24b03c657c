#include "io/read_hair.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace hairlod {
namespace {

template <class T>
T read_at(const std::vector<char>& bytes, size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

}  // namespace

HairStrands read_hair(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open HAIR file");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 128 || std::memcmp(bytes.data(), "HAIR", 4) != 0)
    fail(path, "not a HAIR file (no 128-byte header starting with \"HAIR\")");
  const auto hairs = read_at<std::uint32_t>(bytes, 4), points = read_at<std::uint32_t>(bytes, 8);
  const auto arrays = read_at<std::uint32_t>(bytes, 12), default_segments = read_at<std::uint32_t>(bytes, 16);
  if (!(arrays & 2)) fail(path, "HAIR file has no point array");
  const unsigned long long need = 128ULL + (arrays & 1 ? 2ULL * hairs : 0) + 12ULL * points;
  if (need > bytes.size())
    fail(path, "HAIR header declares " + std::to_string(hairs) + " strands and " + std::to_string(points) +
                   " points, more than its " + std::to_string(bytes.size()) + " bytes hold");
  HairStrands out;
  out.first_point.push_back(0);
  size_t offset = 128;
  long long total = 0;
  for (std::uint32_t h = 0; h < hairs; ++h) {
    const unsigned segments = arrays & 1 ? read_at<std::uint16_t>(bytes, offset + 2 * h) : default_segments;
    total += segments + 1;
    if (total > points) fail(path, "HAIR segment counts need more points than the header's " + std::to_string(points));
    out.first_point.push_back(static_cast<int>(total));
  }
  if (arrays & 1) offset += 2ULL * hairs;
  for (std::uint32_t p = 0; p < points; ++p) {
    const float x = read_at<float>(bytes, offset), y = read_at<float>(bytes, offset + 4), z = read_at<float>(bytes, offset + 8);
    offset += 12;
    out.points.emplace_back(x, y, z);
  }
  if (out.points.empty()) fail(path, "HAIR file holds no points");
  return out;
}

}  // namespace hairlod
