#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `hairsim groom --package DIR --groom FILE`: a groom's binding report.
void add_groom_command(CLI::App& app);

}  // namespace hairlod
