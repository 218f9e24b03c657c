#include "scalp_tools/synth_head_command.h"

#include <iostream>
#include <memory>

#include "core/error.h"
#include "geometry/mesh_topology.h"
#include "io/write_obj.h"
#include "synth/synthetic_head.h"

namespace hairlod {

void add_synth_head_command(CLI::App& app) {
  struct Options {
    std::string out;
    int subdivisions = SyntheticHeadParams{}.subdivisions;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "synth-head",
      "Write the built-in synthetic head: a smooth closed head-and-neck surface (metres, +Y up,\n"
      "+Z front) with an analytic inside test and a known scalp region, as an OBJ with groups\n"
      "'skin' and 'scalp'. It is the default input of every command and the tests' analytic referee.");
  cmd->add_option("--out", opt->out, "Output OBJ file")->required();
  cmd->add_option("--subdivisions", opt->subdivisions,
                  "Geodesic sphere levels: 20*4^n faces (5 gives 20480)")
      ->check(CLI::Range(1, 8))->capture_default_str();
  cmd->callback([opt] {
    SyntheticHeadParams params;
    params.subdivisions = opt->subdivisions;
    const TriMesh mesh = make_synthetic_head(params);
    const MeshTopology t = mesh_topology(mesh);
    if (t.border_edges != 0 || t.euler_characteristic() != 2)
      throw Error("internal: synthetic head is not a closed sphere");
    write_obj(mesh, opt->out,
              "hairlod synthetic head (scalp_tools synth-head --subdivisions " +
                  std::to_string(params.subdivisions) + ")\nmetres, +Y up, +Z front");
    std::cout << "wrote " << opt->out << ": " << t.vertices << " vertices, " << t.faces
              << " faces\n";
  });
}

}  // namespace hairlod
