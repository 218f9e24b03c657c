#include "scalp_tools/inspect_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "scalp_tools/frame_options.h"

namespace hairlod {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::string mm_triple(const nlohmann::json& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4f, %.4f, %.4f)", v[0].get<double>(), v[1].get<double>(),
                v[2].get<double>());
  return buf;
}

std::string fixed2(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", x);
  return b;
}

void print_text(const nlohmann::json& j) {
  std::cout << "file:                 " << j["source"]["path"].get<std::string>() << "\n"
            << "vertices:             " << j["vertices"] << "  (file had "
            << j["import"]["source_vertices"] << " before welding)\n"
            << "faces:                " << j["faces"] << "\n"
            << "components:           " << j["components"] << "\n"
            << "border edges:         " << j["border_edges"] << "\n"
            << "non-manifold edges:   " << j["nonmanifold_edges"] << "\n"
            << "Euler characteristic: " << j["euler_characteristic"] << "\n"
            << "units:                " << j["units"].get<std::string>()
            << (j["units_detected"].get<bool>() ? "  (detected: head breadth " +
                                                      std::to_string(j["head_breadth_m"].get<double>()) + " m)"
                                                : "  (given)")
            << "\n"
            << "frame:                " << j["frame"]["method"].get<std::string>()
            << (j["frame"].contains("confidence") ? " (confidence " + fixed2(j["frame"]["confidence"].get<double>()) + ")" : "")
            << "\n"
            << "head_from_file:       " << j["frame"]["head_from_file"][0].dump() << "\n"
            << "                      " << j["frame"]["head_from_file"][1].dump() << "\n"
            << "                      " << j["frame"]["head_from_file"][2].dump() << "\n"
            << "bbox (m):             min " << mm_triple(j["bbox_m"]["min"]) << "  max "
            << mm_triple(j["bbox_m"]["max"]) << "\n";
}

}  // namespace

nlohmann::json inspection_json(const ImportRequest& request, const ImportResult& imported,
                               const MeshTopology& topology) {
  const Bounds3 box = bounds(imported.mesh.vertices);
  const ImportReport& r = imported.report;
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& p : imported.mesh.parts) parts.push_back({{"name", p.name}, {"material", p.material}});
  return {
      {"source", {{"path", request.path.string()}}},
      {"vertices", topology.vertices},
      {"faces", topology.faces},
      {"edges", topology.edges},
      {"components", topology.components},
      {"border_edges", topology.border_edges},
      {"nonmanifold_edges", topology.nonmanifold_edges},
      {"euler_characteristic", topology.euler_characteristic()},
      {"bbox_m", {{"min", vec(box.min)}, {"max", vec(box.max)}}},
      {"units", unit_name(r.units)},
      {"units_detected", r.units_detected},
      {"head_breadth_m", r.head_breadth_m},
      {"frame", frame_json(r)},
      {"parts", parts},
      {"import",
       {{"source_vertices", r.source_vertices},
        {"source_faces", r.source_faces},
        {"merged_vertices", r.merged_vertices},
        {"degenerate_faces", r.degenerate_faces},
        {"skipped_points_and_lines", r.skipped_primitives}}},
      {"warnings", r.warnings},
  };
}

void add_inspect_command(CLI::App& app) {
  struct Options {
    std::string path;
    FrameOptions frame;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Load a head mesh (any format assimp reads) into the head frame and report its topology:\n"
      "vertices, faces, components, border and non-manifold edges, Euler characteristic,\n"
      "bounds in metres, units and frame. A clean head is 1 component, 0 border edges, Euler 2.");
  cmd->add_option("HEAD", opt->path, "Mesh file: OBJ, PLY, STL, FBX, DAE/ZAE, glTF, ...")->required();
  add_frame_options(*cmd, opt->frame);
  cmd->add_flag("--json", opt->json, "Print the report as JSON");
  cmd->callback([opt] {
    ImportRequest request = import_request(opt->path, opt->frame);
    request.fall_back_to_file_axes = true;  // a report, not a package: say what was found
    const ImportResult imported = import_mesh(request);
    for (const auto& w : imported.report.warnings) std::cerr << "warning: " << w << "\n";
    const nlohmann::json j = inspection_json(request, imported, mesh_topology(imported.mesh));
    if (opt->json)
      std::cout << j.dump(2) << "\n";
    else
      print_text(j);
  });
}

}  // namespace hairlod
