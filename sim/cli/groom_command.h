#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sim/scene/bind_groom.h"

namespace hairlod {

// `hairsim groom --package DIR --groom FILE`: a groom's binding report.
void add_groom_command(CLI::App& app);

// Where a groom's roots went (bind_groom.h): counts and root distances in mm,
// as `hairsim groom --json` and a run's frames.json report them.
nlohmann::json binding_json(const BoundGroom& groom);

}  // namespace hairlod
