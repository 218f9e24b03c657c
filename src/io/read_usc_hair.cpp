#include "io/read_usc_hair.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "core/error.h"

namespace hairlod {

HairStrands read_usc_hair(const std::filesystem::path& path) {
  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) fail(path, "cannot open the .data file");
  unsigned long long left = file_bytes;
  const auto read_int = [&](const char* what) {
    std::int32_t v;
    if (left < 4 || !in.read(reinterpret_cast<char*>(&v), 4))
      fail(path, std::string(".data file ends where ") + what + " should be (truncated)");
    left -= 4;
    return v;
  };
  const std::int32_t strands = read_int("the strand count");
  if (strands <= 0) fail(path, ".data file declares " + std::to_string(strands) + " strands");
  if (static_cast<unsigned long long>(strands) * 4 > left)
    fail(path, ".data file declares " + std::to_string(strands) + " strands, more than its " +
                   std::to_string(file_bytes) + " bytes can hold");
  HairStrands out;
  out.first_point.reserve(size_t(strands) + 1);
  out.first_point.push_back(0);
  std::vector<float> xyz;
  for (std::int32_t s = 0; s < strands; ++s) {
    const std::int32_t n = read_int("a strand's point count");
    // The strands still to come need 4 bytes each for their counts.
    const unsigned long long after = 4ULL * static_cast<unsigned long long>(strands - s - 1);
    if (n < 0 || 12ULL * static_cast<unsigned long long>(n) + after > left)
      fail(path, ".data strand " + std::to_string(s) + " declares " + std::to_string(n) + " points, more than the " +
                     std::to_string(left) + " bytes left hold (truncated, or counts that do not match the file)");
    xyz.resize(3 * size_t(n));
    if (n > 0 && !in.read(reinterpret_cast<char*>(xyz.data()), std::streamsize(12 * size_t(n))))
      fail(path, "cannot read .data strand " + std::to_string(s));
    left -= 12ULL * n;
    for (std::int32_t p = 0; p < n; ++p) {
      const float* q = xyz.data() + 3 * p;
      if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
        fail(path, ".data strand " + std::to_string(s) + " point " + std::to_string(p) + " is not finite");
      out.points.emplace_back(q[0], q[1], q[2]);
    }
    out.first_point.push_back(int(out.points.size()));
  }
  if (left != 0)
    fail(path, ".data file has " + std::to_string(left) + " bytes after its last strand: counts that do not match the file");
  if (out.points.empty()) fail(path, ".data file holds no points");
  return out;
}

}  // namespace hairlod
