#include "scalp_tools/preprocess.h"

#include <chrono>

#include "core/error.h"
#include "core/interrupt.h"
#include "geometry/mesh_topology.h"
#include "geometry/triangle_quality.h"
#include "scalp_tools/plausibility.h"

namespace hairlod {
namespace {

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

TriangleQuality quality(const TriMesh& m) {
  return {summarize(min_angles_deg(m)), summarize(radius_ratios(m))};
}

}  // namespace

PreprocessResult preprocess(const PreprocessRequest& req, const Progress& progress) {
  PreprocessResult r;
  Stopwatch clock;
  auto done = [&](const std::string& stage) {
    const double s = clock.lap();
    r.timings_s.emplace_back(stage, s);
    if (progress) progress(stage, s);
    throw_if_interrupted();  // Ctrl-C takes effect between stages
  };
  const auto& path = req.import.path;

  r.imported = import_mesh(req.import);
  done("import");

  // Only the skin: helper pieces (eyes, teeth, shells, cubes) play no part.
  const std::vector<int>& skin_faces = r.imported.skin.skin_faces;
  const TriMesh skin = submesh(r.imported.mesh, skin_faces);
  const auto cap = cap_section(skin);
  if (const std::string why = implausible_head(cap); !why.empty()) fail(path, "no plausible scalp: " + why);
  r.landmarks = head_landmarks(skin, *cap);
  r.isolated = isolate_head(skin, r.landmarks, req.isolate);
  for (int& f : r.isolated.source_face) f = skin_faces[f];  // faces of the imported mesh
  done("isolate");

  const ScalpOverride& o = req.scalp_override;
  // Scalp errors ("scalp: 2 boundary loops") are about the head file; override
  // errors already name their own file.
  auto about_head = [&](auto&& stage) {
    try {
      return stage();
    } catch (const Error& e) {
      fail(path, e.what());
    }
  };
  if (o.mask || o.group || o.faces) {
    // Override indices and UVs refer to the imported mesh: select there,
    // then keep only what lies on the isolated head.
    const std::vector<int> chosen = select_scalp_faces(r.imported.mesh, o);
    std::vector<char> on_head(r.imported.mesh.faces.size(), 0);
    for (int f : r.isolated.source_face) on_head[f] = 1;
    std::vector<int> faces;
    for (int f : chosen)
      if (on_head[f]) faces.push_back(f);
    r.separated = about_head([&] {
      return scalp_from_faces(r.imported.mesh, faces, o.mask ? "mask" : o.group ? "group" : "faces");
    });
    r.input_scalp = r.separated.mesh;
  } else {
    // The input's own scalp triangles: what the paper used, and the input
    // quality we report. The remesher gets the patch cut smoothly instead.
    const ScalpPatch whole = about_head([&] {
      return scalp_from_faces(r.isolated.mesh, hairline_faces(r.isolated.mesh, r.landmarks, req.hairline),
                              "hairline-faces");
    });
    r.input_scalp = whole.mesh;
    r.separated = req.remesh_enabled
                      ? about_head([&] { return separate_scalp(r.isolated.mesh, r.landmarks, req.hairline); })
                      : whole;
  }
  r.input_quality = quality(r.input_scalp);
  done("separate");

  if (req.remesh_enabled) {
    r.remeshed = remesh_scalp(r.separated.mesh, req.remesh);
  } else {
    r.remeshed.mesh = r.separated.mesh;
  }
  r.scalp_quality = quality(r.remeshed.mesh);
  r.scalp_area_m2 = surface_area(r.remeshed.mesh);
  done("remesh");

  RootParams rp = req.roots;
  if (req.omit_hidden_depth) rp.omit_below_y_m = r.landmarks.crown.y() - *req.omit_hidden_depth * r.landmarks.cap_breadth_m;
  r.roots = about_head([&] { return place_roots(r.remeshed.mesh, rp); });
  done("roots");
  r.root_uniformity = uniformity(r.roots.position, r.roots.area_m2);
  done("uniformity");
  r.gates = check_plausibility(r);
  done("gates");
  return r;
}

}  // namespace hairlod
