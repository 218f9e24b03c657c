#pragma once
// Stage 5: the package a simulator or a game engine loads, written
// atomically into a folder: head.glb (head, scalp and roots as GL-ready
// primitives) and manifest.json (metrics, parameters, provenance).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scalp_tools/preprocess.h"

namespace hairlod {

nlohmann::json manifest_json(const PreprocessRequest& request, const PreprocessResult& result);

struct PackageFormats {
  bool glb = true;     // DIR/head.glb
  bool gl_raw = false; // DIR/head.bin + DIR/head_layout.json (write_gl_raw.h)
};

// Writes the package and DIR/manifest.json; DIR is replaced as a whole, so
// a failure leaves the previous package (or none), never a partial one.
void write_package(const std::filesystem::path& dir, const PreprocessResult& result, const nlohmann::json& manifest,
                   const PackageFormats& formats = {});

}  // namespace hairlod
