#pragma once
// --up, --front and --units, shared by every command that reads a head.
#include <CLI/CLI.hpp>
#include <string>

#include "io/import_mesh.h"

namespace hairlod {

struct FrameOptions {
  std::string up = "+Y";
  std::string front = "+Z";
  std::string units = "auto";
};

void add_frame_options(CLI::App& command, FrameOptions& options);

// The import request for `path` with these options (already validated by CLI11).
ImportRequest import_request(const std::string& path, const FrameOptions& options);

}  // namespace hairlod
