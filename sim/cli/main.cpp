// hairsim: the lightweight hair simulator that consumes a scalp package.
#include <malloc.h>

#include <CLI/CLI.hpp>

#include "cli/run_cli.h"
#include "core/version.h"
#include "sim/cli/bullet_command.h"
#include "sim/cli/groom_command.h"
#include "sim/cli/guides_command.h"
#include "sim/cli/plan_command.h"
#include "sim/cli/run_command.h"
#include "sim/cli/scale_command.h"
#include "sim/cli/view_command.h"
#include "sim/cli/stability_command.h"
#include "sim/cli/table1_command.h"

int main(int argc, char** argv) {
  // Frame after frame the hair's geometry (tens of MB) is built and freed.
  // glibc hands such blocks back to the kernel on free, and every page of
  // the next frame's then faults in anew: on this project's VMs that made
  // 1000 clusters' geometry 258 ms a frame instead of 55. Keep them.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app(
      "hairsim: grow mass-spring hair skeletons on a scalp package (from scalp_tools\n"
      "preprocess) and simulate them. Metres, seconds, kilograms; head frame +Y up, +Z front.\n"
      "Errors print one line, exit 2.",
      "hairsim");
  app.set_version_flag("--version", std::string("hairsim (hairlod) ") + hairlod::kVersion);
  app.require_subcommand(1);
  hairlod::add_run_command(app);
  hairlod::add_scene_format_command(app);
  hairlod::add_plan_command(app);
  hairlod::add_guides_command(app);
  hairlod::add_groom_command(app);
  hairlod::add_view_command(app);
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: the paper's Table 1, integrator stability, a full head at scale, Bullet as a peer");
  bench->require_subcommand(1);
  hairlod::add_bench_table1_command(*bench);
  hairlod::add_bench_stability_command(*bench);
  hairlod::add_bench_scale_command(*bench);
  hairlod::add_bench_bullet_command(*bench);
  return hairlod::run_cli(app, argc, argv);
}
