#pragma once
// The built-in synthetic head as a file import can read, removed when the
// guard goes out of scope.
#include <filesystem>

#include "synth/synthetic_head.h"

namespace hairlod {

inline constexpr const char* kBuiltinHeadName = "synthetic head (built in)";

class BuiltinHeadFile {
 public:
  explicit BuiltinHeadFile(const SyntheticHeadParams& params = {});
  ~BuiltinHeadFile();
  BuiltinHeadFile(const BuiltinHeadFile&) = delete;
  BuiltinHeadFile& operator=(const BuiltinHeadFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace hairlod
