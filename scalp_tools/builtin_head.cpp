#include "scalp_tools/builtin_head.h"

#include <unistd.h>

#include <atomic>

#include "io/write_obj.h"

namespace hairlod {

BuiltinHeadFile::BuiltinHeadFile(const SyntheticHeadParams& params) {
  static std::atomic<int> serial{0};
  path_ = std::filesystem::temp_directory_path() /
          ("hairlod_synthetic_head_" + std::to_string(::getpid()) + "_" + std::to_string(serial++) + ".obj");
  write_obj(make_synthetic_head(params), path_, "hairlod synthetic head (built in)");
}

BuiltinHeadFile::~BuiltinHeadFile() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace hairlod
