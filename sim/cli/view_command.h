#pragma once
#include <CLI/CLI.hpp>

namespace hairlod {
// hairsim view: a live window (GLFW, OpenGL 3.3) on a scene's hair.
void add_view_command(CLI::App& app);
}  // namespace hairlod
