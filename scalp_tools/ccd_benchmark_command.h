#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools ccd-benchmark --queries DIR --out DIR`.
void add_ccd_benchmark_command(CLI::App& app);

}  // namespace hairlod
