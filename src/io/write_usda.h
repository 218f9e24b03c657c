#pragma once
// Simulated strands as a USD stage in its text form (.usda), written without
// a USD library: one BasisCurves prim "hair" (linear, non-periodic), its
// curveVertexCounts, per-vertex widths, the roots' primvars:groom_root_uv
// (uniform: one UV per curve, the attribute Unreal's groom importer reads)
// and points as time samples, one per frame, streamed as the frames are made.
// Metres, +Y up (metersPerUnit = 1, upAxis = "Y"). Floats are written with 9
// significant digits, so every float32 reads back bit for bit.
#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "io/atomic_write.h"

namespace hairlod {

struct UsdaCurves {
  std::vector<int> points_per_strand;
  std::vector<float> widths_m;              // one per point
  std::vector<Eigen::Vector2f> root_uv;     // one per strand
  int end_time_code = 0;                    // the stage's time codes run from 0 to this (frame indices)
  double time_codes_per_s = 30;             // 1 / the frame's length
};

class UsdaCurvesWriter {
 public:
  // Throws Error naming the path when it cannot be written or the sizes disagree.
  UsdaCurvesWriter(const std::filesystem::path& path, const UsdaCurves& curves);
  // One frame's points (all strands, in order) at a time code after the last
  // one given and at most end_time_code; then finish().
  void add_frame(int time_code, const std::vector<Eigen::Vector3f>& points);
  // Closes the stage and renames it into place (a writer never finished leaves no file).
  void finish();

 private:
  std::filesystem::path path_;
  UsdaCurves curves_;
  size_t points_ = 0;
  int written_ = 0, last_code_ = -1;
  AtomicFile file_;
};

}  // namespace hairlod
