#include "io/write_hair.h"

#include <cstdint>
#include <cstring>

#include "core/error.h"
#include "io/atomic_write.h"

namespace hairlod {

void write_hair(const std::filesystem::path& path, const std::vector<int>& points_per_strand,
                const std::vector<Eigen::Vector3f>& points, std::string_view info) {
  size_t total = 0;
  for (const int n : points_per_strand) {
    if (n < 2 || n > 65536) fail(path, "cannot write a HAIR strand of " + std::to_string(n) + " points");
    total += size_t(n);
  }
  if (total != points.size() || points_per_strand.empty())
    fail(path, "HAIR strands' point counts add up to " + std::to_string(total) + ", not the " +
                   std::to_string(points.size()) + " points given");
  std::string bytes(128 + 2 * points_per_strand.size() + 12 * points.size(), '\0');
  char* out = bytes.data();
  const auto put = [&](size_t offset, const auto& v) { std::memcpy(out + offset, &v, sizeof v); };
  std::memcpy(out, "HAIR", 4);
  put(4, std::uint32_t(points_per_strand.size()));
  put(8, std::uint32_t(points.size()));
  put(12, std::uint32_t(1 | 2));  // segments and points
  put(16, std::uint32_t(0));      // default segments: unused, every strand has its count
  put(20, 1.0f);                  // default thickness
  put(24, 0.0f);                  // default transparency
  for (int c = 0; c < 3; ++c) put(28 + 4 * c, 1.0f);  // default colour
  std::memcpy(out + 40, info.data(), std::min<size_t>(info.size(), 87));
  size_t o = 128;
  for (const int n : points_per_strand) put(o, std::uint16_t(n - 1)), o += 2;
  for (const Eigen::Vector3f& p : points) put(o, p.x()), put(o + 4, p.y()), put(o + 8, p.z()), o += 12;
  write_file_atomically(path, bytes);
}

}  // namespace hairlod
