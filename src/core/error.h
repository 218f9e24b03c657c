#pragma once
// The one exception type for user errors: a bad file, a bad option, a head
// with no scalp. Its message names the file (or option) and the problem, so
// a CLI can print it on one line and exit 2. Invariants use assertions.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace hairlod {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws Error("FILE: PROBLEM").
[[noreturn]] inline void fail(const std::filesystem::path& file, const std::string& problem) {
  throw Error(file.string() + ": " + problem);
}

}  // namespace hairlod
