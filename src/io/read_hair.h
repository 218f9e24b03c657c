#pragma once
// Strands from Cem Yuksel's HAIR format (cyHairFile.h): a 128-byte header
// ("HAIR", uint32 hair count, point count, arrays bitfield [1 segments, 2
// points, 4 thickness, 8 transparency, 16 colours], uint32 default segment
// count, float default thickness, transparency, colour[3], char info[88]),
// then the arrays present, in that order: uint16 segments per hair, float32
// xyz per point, float32 per point, float32 per point, float32 rgb per point.
// Points are in the file's frame and unit.
#include <filesystem>
#include <vector>

#include "geometry/tri_mesh.h"

namespace hairlod {

struct HairStrands {
  std::vector<int> first_point;          // #strands + 1 offsets into points
  std::vector<Eigen::Vector3d> points;   // as stored
  size_t size() const { return first_point.empty() ? 0 : first_point.size() - 1; }
  int count(size_t strand) const { return first_point[strand + 1] - first_point[strand]; }
  const Eigen::Vector3d& root(size_t strand) const { return points[first_point[strand]]; }
};

// Throws Error naming the file for a bad header, a size that is not the one
// its counts and arrays give (checked before anything is allocated, so a
// header claiming 10^9 strands costs nothing), segment counts that do not add
// up to its points, a point that is not finite, or no strands.
HairStrands read_hair(const std::filesystem::path& path);

}  // namespace hairlod
