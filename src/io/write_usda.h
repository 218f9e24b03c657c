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
  int frames = 1;                           // time codes 0 .. frames - 1
  double frames_per_s = 30;
};

class UsdaCurvesWriter {
 public:
  // Throws Error naming the path when it cannot be written or the sizes disagree.
  UsdaCurvesWriter(const std::filesystem::path& path, const UsdaCurves& curves);
  // The next frame's points (all strands, in order); exactly `frames` calls, then finish().
  void add_frame(const std::vector<Eigen::Vector3f>& points);
  // Closes the stage and renames it into place (a writer never finished leaves no file).
  void finish();

 private:
  std::filesystem::path path_;
  UsdaCurves curves_;
  size_t points_ = 0;
  int written_ = 0;
  AtomicFile file_;
};

}  // namespace hairlod
