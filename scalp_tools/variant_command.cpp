#include "scalp_tools/variant_command.h"

#include <Eigen/Geometry>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>

#include "core/error.h"
#include "geometry/head_landmarks.h"
#include "geometry/mesh_topology.h"
#include "io/write_obj.h"
#include "scalp_tools/character_helpers.h"
#include "scalp_tools/frame_options.h"

namespace hairlod {

void add_variant_command(CLI::App& app) {
  struct Options {
    std::string input, out, unit = "m";
    FrameOptions frame;
    int turn_seed = -1;
    bool helpers = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "variant",
      "Write a head as another tool might export it, to test preprocessing on inputs it was not\n"
      "built with: read HEAD into the head frame (as preprocess does), optionally add a character\n"
      "generator's helper geometry as groups (eyeballs, lashes, tongue, a hair-proxy shell, joint\n"
      "cubes, a shirt), turn it by a seeded random rotation, and write it as OBJ in --unit.");
  cmd->add_option("HEAD", o->input, "Head mesh file")->required();
  cmd->add_option("--out", o->out, "Output OBJ")->required();
  add_frame_options(*cmd, o->frame);
  cmd->add_option("--turn-seed", o->turn_seed, "Turn by the uniformly random rotation this seed draws")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--unit", o->unit, "Length unit to write")
      ->check(CLI::IsMember({"m", "dm", "cm", "mm", "in"}))->capture_default_str();
  cmd->add_flag("--helpers", o->helpers, "Add the helper geometry");
  cmd->callback([o] {
    const ImportResult head = import_mesh(import_request(o->input, o->frame));
    TriMesh mesh = submesh(head.mesh, head.skin.skin_faces);
    mesh.corner_uv.clear();
    if (o->helpers) {
      const auto cap = cap_section(mesh);
      if (const std::string why = implausible_head(cap); !why.empty()) fail(o->input, "no head to dress: " + why);
      mesh = add_character_helpers(mesh, head_landmarks(mesh, *cap));
    }
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    if (o->turn_seed >= 0) {
      std::mt19937 rng(static_cast<unsigned>(o->turn_seed));
      std::normal_distribution<double> g;
      turn = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
    }
    const double scale = 1.0 / metres_per_unit(*parse_unit(o->unit));
    for (auto& v : mesh.vertices) v = scale * (turn * v);
    std::ostringstream header;
    header << "hairlod scalp_tools variant of " << std::filesystem::path(o->input).filename().string()
           << (o->helpers ? ", with helpers" : "") << ", unit " << o->unit << "; file_from_head rotation:\n"
           << turn.format(Eigen::IOFormat(6, 0, " ", "\n"));
    write_obj(mesh, o->out, header.str());
    std::cout << "wrote " << o->out << ": " << mesh.vertices.size() << " vertices, " << mesh.faces.size() << " faces, "
              << mesh.parts.size() << " parts\n";
  });
}

}  // namespace hairlod
