#pragma once
// A scalp package preprocessed and written for a test, as a user's run would
// read it (scalp_tools preprocess, then read_package from the folder).
#include <filesystem>
#include <string>

#include "scalp_tools/package.h"
#include "support/test_paths.h"

namespace hairlod::test {

// Preprocesses req and writes the package to temp_dir(name)/package (temp_dir empties that folder
// first); returns the folder.
inline std::filesystem::path written_package(const std::string& name, const PreprocessRequest& req) {
  const PreprocessResult r = preprocess(req);
  const std::filesystem::path dir = temp_dir(name) / "package";
  write_package(dir, r, manifest_json(req, r));
  return dir;
}

}  // namespace hairlod::test
