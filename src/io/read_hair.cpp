#include "io/read_hair.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <fstream>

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
  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) fail(path, "cannot open HAIR file");
  std::vector<char> bytes(128);
  if (file_bytes < 128 || !in.read(bytes.data(), 128) || std::memcmp(bytes.data(), "HAIR", 4) != 0)
    fail(path, "not a HAIR file (no 128-byte header starting with \"HAIR\")");
  const auto hairs = read_at<std::uint32_t>(bytes, 4), points = read_at<std::uint32_t>(bytes, 8);
  const auto arrays = read_at<std::uint32_t>(bytes, 12), default_segments = read_at<std::uint32_t>(bytes, 16);
  if (!(arrays & 2)) fail(path, "HAIR file has no point array");
  if (hairs == 0) fail(path, "HAIR file holds 0 strands");
  // The size the header implies, every array it names (all 64-bit: no overflow).
  const unsigned long long per_point = 12ULL + (arrays & 4 ? 4 : 0) + (arrays & 8 ? 4 : 0) + (arrays & 16 ? 12 : 0);
  const unsigned long long need = 128ULL + (arrays & 1 ? 2ULL * hairs : 0) + per_point * points;
  if (need != file_bytes)
    fail(path, "HAIR header declares " + std::to_string(hairs) + " strands and " + std::to_string(points) +
                   " points (" + std::to_string(need) + " bytes with its arrays), but the file has " +
                   std::to_string(file_bytes) + " bytes: " + (need > file_bytes ? "truncated" : "trailing bytes") +
                   " or a wrong header");
  // Every strand has at least one point, so no more strands than points: without a
  // segment array a header could claim 10^9 strands in 128 bytes (found by fuzz_hair).
  if (hairs > points)
    fail(path, "HAIR header declares " + std::to_string(hairs) + " strands but only " + std::to_string(points) + " points");
  if (points > std::uint32_t(std::numeric_limits<int>::max())) fail(path, "HAIR file has more than 2^31 points");
  const size_t segments_bytes = arrays & 1 ? 2 * size_t(hairs) : 0;
  bytes.resize(segments_bytes + 12 * size_t(points));  // bounded by the file's size, checked above
  if (!in.read(bytes.data(), std::streamsize(bytes.size()))) fail(path, "cannot read the HAIR file's arrays");
  HairStrands out;
  out.first_point.reserve(size_t(hairs) + 1);
  out.first_point.push_back(0);
  unsigned long long total = 0;
  for (std::uint32_t h = 0; h < hairs; ++h) {
    total += (arrays & 1 ? read_at<std::uint16_t>(bytes, 2 * size_t(h)) : default_segments) + 1ULL;
    if (total > points)
      fail(path, "HAIR segment counts need more points than the header's " + std::to_string(points) + " (at strand " +
                     std::to_string(h) + ")");
    out.first_point.push_back(static_cast<int>(total));
  }
  if (total != points)
    fail(path, "HAIR segment counts add up to " + std::to_string(total) + " points, the header says " +
                   std::to_string(points));
  out.points.reserve(points);
  for (std::uint32_t p = 0; p < points; ++p) {
    const size_t o = segments_bytes + 12 * size_t(p);
    const float x = read_at<float>(bytes, o), y = read_at<float>(bytes, o + 4), z = read_at<float>(bytes, o + 8);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail(path, "HAIR point " + std::to_string(p) + " is not finite (NaN or infinite coordinates)");
    out.points.emplace_back(x, y, z);
  }
  return out;
}

}  // namespace hairlod
