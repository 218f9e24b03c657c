#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {
// hairsim plan: the least level-of-detail model a scene's camera path needs (sim/studies/lod_plan.h).
void add_plan_command(CLI::App& app);
}  // namespace hairlod
