// scalp_tools: head mesh in, scalp and roots out (CGAL inside).
#include <CLI/CLI.hpp>

#include "cli/run_cli.h"
#include "core/version.h"
#include "scalp_tools/batch_command.h"
#include "scalp_tools/ccd_benchmark_command.h"
#include "scalp_tools/compare_collision_command.h"
#include "scalp_tools/hair_textures_command.h"
#include "scalp_tools/inspect_command.h"
#include "scalp_tools/preprocess_command.h"
#include "scalp_tools/render_command.h"
#include "scalp_tools/study_roots_command.h"
#include "scalp_tools/variant_command.h"
#include "scalp_tools/synth_head_command.h"

int main(int argc, char** argv) {
  CLI::App app(
      "scalp_tools: turn a head mesh into a scalp and a root set for hair.\n"
      "All lengths are metres and the head frame is +Y up, +Z front (glTF's); each command\n"
      "takes --up/--front/--units to bring a file into it. Errors print one line, exit 2.",
      "scalp_tools");
  app.set_version_flag("--version", std::string("scalp_tools (hairlod) ") + hairlod::kVersion);
  app.require_subcommand(1);
  hairlod::add_batch_command(app);
  hairlod::add_compare_collision_command(app);
  hairlod::add_ccd_benchmark_command(app);
  hairlod::add_hair_textures_command(app);
  hairlod::add_inspect_command(app);
  hairlod::add_preprocess_command(app);
  hairlod::add_render_command(app);
  hairlod::add_study_roots_command(app);
  hairlod::add_synth_head_command(app);
  hairlod::add_variant_command(app);
  return hairlod::run_cli(app, argc, argv);
}
