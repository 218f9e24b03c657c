#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools batch`: preprocess a collection of heads, one package each.
void add_batch_command(CLI::App& app);

}  // namespace hairlod
