// hairsim: the lightweight hair simulator that consumes a scalp package.
#include <CLI/CLI.hpp>

#include "cli/run_cli.h"
#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app(
      "hairsim: grow mass-spring hair skeletons on a scalp package (from scalp_tools\n"
      "preprocess) and simulate them. Metres, seconds, kilograms; head frame +Y up, +Z front.\n"
      "This build has no simulation subcommands yet; errors print one line, exit 2.",
      "hairsim");
  app.set_version_flag("--version", std::string("hairsim (hairlod) ") + hairlod::kVersion);
  app.require_subcommand(1);
  return hairlod::run_cli(app, argc, argv);
}
