#pragma once
// --up, --front, --frame-from, --units and --exclude-group, shared by every
// command that reads a head; and the frame's JSON for reports and manifests.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/import_mesh.h"

namespace hairlod {

struct FrameOptions {
  std::string up = "auto";
  std::string front = "auto";
  std::string frame_from;  // a manifest.json, or 9 or 16 numbers (row-major head_from_file)
  std::string units = "auto";
  std::vector<std::string> exclude_groups;
};

void add_frame_options(CLI::App& command, FrameOptions& options);

// The import request for `path` with these options; throws Error for a bad combination or matrix.
ImportRequest import_request(const std::string& path, const FrameOptions& options);

// {"head_from_file": 4x4 rows (rotation times the unit's scale, no translation),
//  "method", "source", "confidence", and the automatic estimate's evidence}.
nlohmann::json frame_json(const ImportReport& report);

}  // namespace hairlod
