#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `hairsim bench bullet --package DIR --out DIR`, under the `bench` app.
void add_bench_bullet_command(CLI::App& bench);

}  // namespace hairlod
