#pragma once
// Strands to Cem Yuksel's HAIR format (the layout io/read_hair.h reads): the
// header, the segments array (uint16 per strand) and the points (float32
// xyz), nothing else; written to a temporary name and renamed.
#include <Eigen/Core>
#include <filesystem>
#include <string_view>
#include <vector>

namespace hairlod {

// points_per_strand[s] points of strand s, one after another in points.
// info: the header's 88-byte text, cut to 87 bytes. Throws Error naming the
// path when it cannot be written or a strand has fewer than 2 or more than
// 65 536 points (a HAIR segment count is 16 bits).
void write_hair(const std::filesystem::path& path, const std::vector<int>& points_per_strand,
                const std::vector<Eigen::Vector3f>& points, std::string_view info);

}  // namespace hairlod
