#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools preprocess --input HEAD --out DIR [options]`.
void add_preprocess_command(CLI::App& app);

}  // namespace hairlod
