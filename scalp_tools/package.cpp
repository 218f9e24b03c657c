#include "scalp_tools/package.h"


#include <cmath>

#include "core/error.h"
#include "core/sha256.h"
#include "core/version.h"
#include "geometry/mesh_topology.h"
#include "gl/package_format.h"
#include "gl/write_gl_raw.h"
#include "gl/write_glb.h"
#include "io/atomic_write.h"
#include "io/staged_folder.h"
#include "scalp_tools/frame_options.h"

namespace hairlod {
namespace {

nlohmann::json summary_json(const Summary& s) { return {{"min", s.min}, {"p5", s.p5}, {"median", s.median}}; }

nlohmann::json ear_span_json(const EarSpan& e) {
  return {{"azimuth_min_rad", e.azimuth_min_rad}, {"azimuth_max_rad", e.azimuth_max_rad}, {"top_depth", e.top_depth}};
}

// Side +X first. Depths in skull-cap breadths below the crown.
nlohmann::json ear_json(const Ear& e) {
  static const char* names[] = {"unclear", "found", "absent"};
  nlohmann::json j = {{"finding", names[e.finding]}};
  if (e.finding == Ear::found) j["span"] = ear_span_json(e.span), j["tip_m"] = {e.tip.x(), e.tip.y(), e.tip.z()};
  return j;
}

GlPrimitive roots_primitive(const RootSet& roots) {
  PrimitiveBuilder b(package_format::kRoots, GlMode::points);
  b.attribute(package_format::kPosition, 3)
      .attribute(package_format::kNormal, 3)
      .attribute(package_format::kTangent, 4)
      .attribute(package_format::kFace, 1)
      .attribute(package_format::kBarycentric, 3);
  for (size_t i = 0; i < roots.size(); ++i) {
    const auto &p = roots.position[i], &n = roots.normal[i], &t = roots.tangent[i], &w = roots.barycentric[i];
    b.vertex({float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z()), float(t.x()),
              float(t.y()), float(t.z()), 1.f, float(roots.face[i]), float(w.x()), float(w.y()), float(w.z())});
  }
  GlPrimitive prim = b.finish();
  prim.colour[0] = 0.30f, prim.colour[1] = 0.15f, prim.colour[2] = 0.06f;  // dark brown, like hair
  return prim;
}

nlohmann::json left_out_json(const ImportResult& imported) {
  nlohmann::json pieces = nlohmann::json::array();
  for (const LeftOutPiece& p : imported.skin.left_out)
    pieces.push_back({{"parts", p.parts}, {"faces", p.faces}, {"area_m2", p.area}, {"share_of_skin", p.share_of_skin},
                      {"where", p.inside ? "inside the skin" : "outside the skin"},
                      {"why", "a separate piece smaller than the skin (the largest piece)"}});
  return {{"excluded_faces", imported.report.excluded_faces}, {"pieces", pieces}};
}

nlohmann::json gates_json(const std::vector<Gate>& gates) {
  nlohmann::json j = nlohmann::json::array();
  for (const Gate& g : gates) {
    nlohmann::json range = nlohmann::json::array();
    for (double x : {g.low, g.high}) range.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
    j.push_back({{"measure", g.measure}, {"value", g.value}, {"unit", g.unit}, {"range", range}, {"pass", g.pass}});
  }
  return j;
}

}  // namespace

nlohmann::json manifest_json(const PreprocessRequest& req, const PreprocessResult& r) {
  const auto& rp = req.roots;
  const auto& hp = req.hairline;
  int max_level = 0, min_level = 1 << 20;
  for (int l : r.roots.level) max_level = std::max(max_level, l), min_level = std::min(min_level, l);
  nlohmann::json timings = nlohmann::json::object();
  double total = 0;
  for (const auto& [stage, s] : r.timings_s) timings[stage] = s, total += s;
  timings["total"] = total;
  const MeshTopology head_topology = mesh_topology(r.imported.mesh);
  return {
      {"generator", std::string("hairlod scalp_tools ") + kVersion},
      {"units", "m"},
      {"frame", frame_json(r.imported.report)},
      {"left_out", left_out_json(r.imported)},
      {"plausibility", gates_json(r.gates)},
      {"source", {{"path", req.import.path.string()},
                  {"sha256", sha256_file_hex(req.import.path)},
                  {"units", unit_name(r.imported.report.units)},
                  {"units_detected", r.imported.report.units_detected}}},
      {"head", {{"vertices", r.imported.mesh.vertices.size()}, {"faces", r.imported.mesh.faces.size()},
                {"components", head_topology.components}, {"border_edges", head_topology.border_edges},
                {"isolated_faces", r.isolated.mesh.faces.size()}, {"cut_y_m", r.isolated.cut_y_m},
                {"crown_m", {r.landmarks.crown.x(), r.landmarks.crown.y(), r.landmarks.crown.z()}},
                {"cap_breadth_m", r.landmarks.cap_breadth_m},
                {"ears", {ear_json(r.landmarks.ear[0]), ear_json(r.landmarks.ear[1])}}}},
      {"scalp", {{"method", r.separated.method},
                 {"faces", r.remeshed.mesh.faces.size()},
                 {"vertices", r.remeshed.mesh.vertices.size()},
                 {"area_m2", r.scalp_area_m2},
                 {"boundary_loops", r.separated.boundary_loops},
                 {"hausdorff_m", r.remeshed.hausdorff_m},
                 {"hausdorff_error_bound_m", req.remesh_enabled ? kHausdorffErrorBound_m : 0.0},
                 {"target_edge_m", r.remeshed.target_edge_m},
                 {"input_faces", r.separated.mesh.faces.size()},
                 {"min_angle_deg", summary_json(r.scalp_quality.min_angle_deg)},
                 {"input_min_angle_deg", summary_json(r.input_quality.min_angle_deg)},
                 {"radius_ratio", {{"min", r.scalp_quality.radius_ratio.min}, {"median", r.scalp_quality.radius_ratio.median}}},
                 {"input_radius_ratio", {{"min", r.input_quality.radius_ratio.min}, {"median", r.input_quality.radius_ratio.median}}}}},
      {"roots", {{"count", r.roots.size()},
                 {"scheme", subdivision_name(rp.scheme)},
                 {"levels", {{"min", r.roots.size() ? min_level : 0}, {"max", max_level}}},
                 {"area_m2", r.roots.area_m2},
                 {"density_per_cm2", r.roots.area_m2 > 0 ? r.roots.size() / (r.roots.area_m2 * 1e4) : 0.0},
                 {"nn_cv", r.root_uniformity.nn_cv},
                 {"clark_evans", r.root_uniformity.clark_evans},
                 {"min_dist_ratio", r.root_uniformity.min_dist_ratio},
                 {"mean_nn_m", r.root_uniformity.mean_nn_m}}},
      {"params", {{"units", req.import.units ? unit_name(*req.import.units) : "auto"},
                  {"isolate_keep_depth", req.isolate.keep_depth},
                  {"hairline", {{"front_depth", hp.front_depth}, {"back_depth", hp.back_depth},
                                {"shape_exponent", hp.shape_exponent}, {"ear_clearance", hp.ear_clearance},
                                {"ear_margin_rad", hp.ear_margin_rad}, {"ear_falloff_rad", hp.ear_falloff_rad},
                                {"typical_ear", ear_span_json(hp.typical_ear)}}},
                  {"scalp_override", {{"mask", req.scalp_override.mask ? req.scalp_override.mask->string() : ""},
                                      {"group", req.scalp_override.group.value_or("")},
                                      {"faces", req.scalp_override.faces ? req.scalp_override.faces->string() : ""}}},
                  {"remesh", {{"enabled", req.remesh_enabled}, {"target_edge_m", req.remesh.target_edge_m},
                              {"target_faces", req.remesh.target_faces.value_or(0)},
                              {"iterations", req.remesh.iterations}, {"relaxation_steps", req.remesh.relaxation_steps},
                              {"angle_smoothing_iterations", req.remesh.angle_smoothing_iterations},
                              {"corner_turn_deg", req.remesh.corner_turn_deg}}},
                  {"roots", {{"scheme", subdivision_name(rp.scheme)}, {"density_per_cm2", rp.density_per_cm2},
                             {"count", rp.count.value_or(0)}, {"uniform_level", rp.uniform_level.value_or(-1)},
                             {"omit_hidden_depth", req.omit_hidden_depth.value_or(0)}}}}},
      {"timings_s", timings},
      {"warnings", r.imported.report.warnings},
  };
}

void write_package(const std::filesystem::path& dir, const PreprocessResult& r, const nlohmann::json& manifest,
                   const PackageFormats& formats) {
  StagedFolder out(dir, "package", {package_format::kManifestFile, package_format::kGlbFile, package_format::kRawLayoutFile});
  const std::filesystem::path& staging = out.dir();
  // The skin only: helper pieces (eyes, a hair-proxy shell, cubes) are no collider.
  GlPrimitive head = triangle_mesh_primitive(package_format::kHead, submesh(r.imported.mesh, r.imported.skin.skin_faces));
  GlPrimitive scalp = triangle_mesh_primitive(package_format::kScalp, r.remeshed.mesh);
  scalp.colour[0] = 0.35f, scalp.colour[1] = 0.22f, scalp.colour[2] = 0.12f;
  head.colour[0] = 0.85f, head.colour[1] = 0.68f, head.colour[2] = 0.58f;
  const std::vector<GlPrimitive> prims = {head, scalp, roots_primitive(r.roots)};
  if (formats.glb) write_glb(staging / package_format::kGlbFile, prims);
  if (formats.gl_raw) write_gl_raw(staging / package_format::kRawFile, staging / package_format::kRawLayoutFile, prims);
  // The manifest last: a folder with it was written whole.
  write_file_atomically(staging / package_format::kManifestFile, manifest.dump(2) + "\n");
  out.commit();
}

}  // namespace hairlod
