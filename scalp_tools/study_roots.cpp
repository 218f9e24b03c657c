#include "scalp_tools/study_roots.h"

#include <chrono>

#include "geometry/triangle_quality.h"
#include "scalp_tools/cgal/sample_surface.h"
#include "scalp_tools/poisson_disk.h"
#include "scalp_tools/preprocess.h"

namespace hairlod {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

StudyResult study_roots(const std::vector<StudyHead>& heads, const StudyParams& params,
                        const std::function<void(const std::string&)>& progress) {
  StudyResult out;
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  for (const StudyHead& head : heads) {
    PreprocessRequest req;
    req.import.path = head.path;
    req.remesh_enabled = false;
    const PreprocessResult input = preprocess(req);
    req.remesh_enabled = true;
    req.remesh.target_faces = static_cast<long long>(input.remeshed.mesh.faces.size());
    const PreprocessResult remeshed = preprocess(req);
    StudyHeadInfo info{head.name,
                       static_cast<long long>(input.remeshed.mesh.faces.size()),
                       static_cast<long long>(remeshed.remeshed.mesh.faces.size()),
                       input.scalp_quality.min_angle_deg.median,
                       remeshed.scalp_quality.min_angle_deg.median,
                       input.scalp_quality.min_angle_deg.min,
                       remeshed.scalp_quality.min_angle_deg.min,
                       input.scalp_area_m2};
    out.heads.push_back(info);
    say(head.name + ": input scalp " + std::to_string(info.input_faces) + " faces, remeshed " +
        std::to_string(info.remeshed_faces));

    std::vector<long long> counts;
    for (const auto& [scalp_name, mesh] : {std::pair<std::string, const TriMesh*>{"input", &input.remeshed.mesh},
                                          {"remeshed", &remeshed.remeshed.mesh}})
      for (Subdivision scheme : {Subdivision::centroid, Subdivision::midpoint})
        for (int level = 1; level <= params.max_level; ++level) {
          RootParams rp;
          rp.scheme = scheme;
          rp.uniform_level = level;
          rp.max_roots = 50'000'000;
          const auto t = std::chrono::steady_clock::now();
          const RootSet roots = place_roots(*mesh, rp);
          const double s = seconds_since(t);
          out.rows.push_back({head.name, scalp_name, subdivision_name(scheme), level,
                              static_cast<long long>(roots.size()), uniformity(roots.position, roots.area_m2), s});
          if (scalp_name == "input") counts.push_back(static_cast<long long>(roots.size()));
          say(head.name + " " + scalp_name + " " + subdivision_name(scheme) + " level " + std::to_string(level) +
              ": " + std::to_string(roots.size()) + " roots");
        }
    // Baselines on the input scalp's surface at the input sets' counts.
    for (long long n : counts) {
      if (n > params.max_baseline_count) continue;
      auto t = std::chrono::steady_clock::now();
      const auto random = random_surface_samples(input.remeshed.mesh, n, params.seed);
      out.rows.push_back({head.name, "input", "random", -1, n, uniformity(random, input.scalp_area_m2), seconds_since(t)});
      t = std::chrono::steady_clock::now();
      const auto candidates = random_surface_samples(input.remeshed.mesh, 4 * n, params.seed + 1);
      const auto poisson = eliminate_to_poisson_disk(candidates, n, input.scalp_area_m2);
      out.rows.push_back({head.name, "input", "poisson", -1, n, uniformity(poisson, input.scalp_area_m2), seconds_since(t)});
      say(head.name + " baselines at " + std::to_string(n));
    }
  }
  return out;
}

}  // namespace hairlod
