#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {

// `hairsim run --scene FILE --out DIR`.
void add_run_command(CLI::App& app);

// `hairsim scene-format`: the scene file's keys as Markdown.
void add_scene_format_command(CLI::App& app);

}  // namespace hairlod
