#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `hairsim bench table1 --package DIR --out DIR`, under the `bench` app.
void add_bench_table1_command(CLI::App& bench);

}  // namespace hairlod
