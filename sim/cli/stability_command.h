#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `hairsim bench stability [--out DIR] [--quick] [--seed N]`, under the `bench` app.
void add_bench_stability_command(CLI::App& bench);

}  // namespace hairlod
