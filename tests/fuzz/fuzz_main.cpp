// libFuzzer's entry for one target of fuzz_targets.h, chosen at compile time
// (HAIRLOD_FUZZ_TARGET: fuzz_NAME is built from this file once per target).
#include <cstdio>
#include <cstdlib>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  static const hairlod::fuzz::FuzzTarget* target = [] {
    const auto* t = hairlod::fuzz::find_target(HAIRLOD_FUZZ_TARGET);
    if (!t) std::fprintf(stderr, "no fuzz target '%s'\n", HAIRLOD_FUZZ_TARGET), std::abort();
    return t;
  }();
  target->check(data, size);
  return 0;
}
