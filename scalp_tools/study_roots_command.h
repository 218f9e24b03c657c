#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools study-roots --out DIR`.
void add_study_roots_command(CLI::App& app);

}  // namespace hairlod
