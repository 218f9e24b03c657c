#pragma once
// What other tools take from a package's manifest.json: the frame the head
// was imported with (frame.head_from_file, the unit's scale included) and the
// unit the source was read in.
#include <filesystem>
#include <optional>

#include <Eigen/Core>

#include "geometry/head_frame.h"

namespace hairlod {

struct ManifestFrame {
  Eigen::Matrix3d head_from_file = Eigen::Matrix3d::Identity();  // the 4x4's rotation and scale
  std::optional<LengthUnit> units;                               // source.units, when it names a unit
};

// Throws Error naming the file when it is not JSON, or has no frame.head_from_file
// of 3 or 4 rows of 3 or 4 finite numbers whose 3x3 is invertible.
ManifestFrame read_manifest_frame(const std::filesystem::path& file);

}  // namespace hairlod
