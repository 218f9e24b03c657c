#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `hairsim run --scene FILE --out DIR`.
void add_run_command(CLI::App& app);

}  // namespace hairlod
