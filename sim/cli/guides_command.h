#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {
// hairsim guides: a full head of render strands interpolated from simulated guides, timed.
void add_guides_command(CLI::App& app);
}  // namespace hairlod
