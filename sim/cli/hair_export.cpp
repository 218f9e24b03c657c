#include "sim/cli/hair_export.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "io/write_hair.h"

namespace hairlod {

std::vector<int> scene_recorded_frames(const Scene& sc) {
  std::set<int> codes(sc.outputs.render_frames.begin(), sc.outputs.render_frames.end());
  const int frames = scene_frames(sc);
  for (int f = 0; f <= frames; f += sc.outputs.frames_every) codes.insert(f);
  return {codes.begin(), codes.end()};
}

HairExport::HairExport(const Scene& sc, const Eigen::Vector3d& centre, const std::filesystem::path& dir, int last)
    : scene_(sc), centre_(centre), dir_(dir), last_code_(last) {}

void HairExport::add(const RunFrame& f) {
  const int masses = scene_.hair.masses;
  if (counts_.empty()) counts_.assign(f.positions.size() / size_t(masses), masses);
  if (scene_.outputs.hair_files) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.hair", f.index);
    write_hair(dir_ / "hair" / name, counts_, f.positions,
               "hairlod frame " + std::to_string(f.index) + ", metres, world frame, +Y up");
    ++hair_files_;
  }
  if (!scene_.outputs.usda) return;
  if (!usda_) {
    UsdaCurves c;
    c.points_per_strand = counts_;
    for (size_t s = 0; s < counts_.size(); ++s) {
      for (int m = 0; m < masses; ++m) c.widths_m.push_back(float(8e-5 * (1 - 0.5 * m / std::max(1, masses - 1))));
      const Eigen::Vector3d root_head = f.pose.inverse() * f.positions[s * size_t(masses)].cast<double>();
      const Eigen::Vector3d d = (root_head - centre_).normalized();
      c.root_uv.emplace_back(float(0.5 + std::atan2(d.x(), d.z()) / (2 * M_PI)), float(0.5 + std::asin(d.y()) / M_PI));
    }
    c.end_time_code = last_code_;
    c.time_codes_per_s = 1 / scene_.time.frame_s;
    usda_.emplace(dir_ / "hair.usda", c);
  }
  usda_->add_frame(f.index, f.positions);
}

void HairExport::commit() {
  if (usda_) usda_->finish();
}

}  // namespace hairlod
