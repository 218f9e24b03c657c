#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools compare-collision --package DIR --out DIR`.
void add_compare_collision_command(CLI::App& app);

}  // namespace hairlod
