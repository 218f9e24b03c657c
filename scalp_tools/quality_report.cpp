#include "scalp_tools/quality_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iterator>
#include <numeric>
#include <random>

#include "geometry/triangle_quality.h"
#include "io/atomic_write.h"
#include "io/run_plot.h"

namespace hairlod {
namespace {

// At most `limit` points, a seeded random subset (a stride would alias with
// the face order of the roots and draw false gaps).
nlohmann::json points(const std::vector<Eigen::Vector3d>& p, size_t limit) {
  std::vector<size_t> index(p.size());
  std::iota(index.begin(), index.end(), size_t{0});
  if (index.size() > limit) {
    std::vector<size_t> chosen;
    std::sample(index.begin(), index.end(), std::back_inserter(chosen), limit, std::mt19937(1));
    index.swap(chosen);
  }
  nlohmann::json out = nlohmann::json::array();
  for (size_t i : index) out.push_back({p[i].x(), p[i].y(), p[i].z()});
  return out;
}

}  // namespace

void write_quality_report(const std::filesystem::path& dir, const PreprocessResult& r, const std::string& title) {
  const nlohmann::json data = {
      {"title", title},
      {"input_min_angles_deg", min_angles_deg(r.input_scalp)},
      {"scalp_min_angles_deg", min_angles_deg(r.remeshed.mesh)},
      {"crown", {r.landmarks.crown.x(), r.landmarks.crown.y(), r.landmarks.crown.z()}},
      {"head_points", points(r.isolated.mesh.vertices, 20000)},
      {"root_points", points(r.roots.position, 30000)},
  };
  const auto json_path = dir / "quality_data.json";
  write_file_atomically(json_path, data.dump() + "\n");
  run_plot("quality", {json_path.string(), (dir / "quality.png").string()});
}

}  // namespace hairlod
