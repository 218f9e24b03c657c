#pragma once
// A run's recorded frames for other tools (outputs.hair_files, outputs.usda):
// DIR/hair/frame_NNNN.hair (Cem Yuksel's HAIR, io/write_hair.h) and
// DIR/hair.usda (USD BasisCurves, io/write_usda.h: time code = frame index,
// widths tapering from 80 to 40 um, primvars:groom_root_uv the root's
// direction from the drape centre as longitude and latitude in [0, 1]).
// Positions are the world frame's, metres, as frames.bin's.
#include <filesystem>
#include <memory>
#include <optional>

#include "io/write_usda.h"
#include "sim/scene/run_scene.h"

namespace hairlod {

class HairExport {
 public:
  // last_time_code: the last frame index the run records (scene_recorded_frames).
  HairExport(const Scene& scene, const Eigen::Vector3d& drape_centre, const std::filesystem::path& dir, int last_time_code);
  void add(const RunFrame& f);
  void commit();  // the stage renamed into place (HAIR files are each written whole)
  int hair_files() const { return hair_files_; }

 private:
  const Scene& scene_;
  Eigen::Vector3d centre_;
  std::filesystem::path dir_;
  int last_code_;
  std::vector<int> counts_;
  std::optional<UsdaCurvesWriter> usda_;
  int hair_files_ = 0;
};

// The frame indices a run of the scene records, in order: 0, every
// frames_every-th and every render frame (run_scene.h).
std::vector<int> scene_recorded_frames(const Scene& scene);

}  // namespace hairlod
