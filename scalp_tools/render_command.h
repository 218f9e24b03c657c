#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `scalp_tools render DIR|FILE.glb --out PNG [--view ...] [--size WxH]`.
void add_render_command(CLI::App& app);

}  // namespace hairlod
