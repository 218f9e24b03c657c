#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools hair-textures --out DIR`.
void add_hair_textures_command(CLI::App& app);

}  // namespace hairlod
