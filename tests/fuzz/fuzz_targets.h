#pragma once
// One fuzz target per reader of a user's file. Each check hands the bytes to
// the reader as a file of its kind, and holds the reader to its contract:
// it returns an object that is valid (checked here), or throws hairlod::Error.
// Anything else is a failure: a crash or a sanitizer report, another
// exception (libFuzzer reports it as a crash), or an object that breaks its
// invariants (the check aborts, naming it). Allocation caps are libFuzzer's
// (tests/fuzz/run.sh); the regression test (tests/fuzz/test_fuzz_regressions.cpp)
// runs the same checks on every committed input.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hairlod::fuzz {

struct FuzzTarget {
  const char* name;    // fuzz_NAME, tests/fuzz/regressions/NAME/
  const char* reader;  // what it reads, for the report
  void (*check)(const std::uint8_t* data, size_t size);
};

// Every target, in the order run.sh runs them.
extern const FuzzTarget kTargets[];
extern const size_t kTargetCount;
const FuzzTarget* find_target(std::string_view name);

}  // namespace hairlod::fuzz
