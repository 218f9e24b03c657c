#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools synth-head --out FILE`.
void add_synth_head_command(CLI::App& app);

}  // namespace hairlod
