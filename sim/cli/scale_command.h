#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `hairsim bench scale --package DIR --out DIR`, under the `bench` app.
void add_bench_scale_command(CLI::App& bench);

}  // namespace hairlod
