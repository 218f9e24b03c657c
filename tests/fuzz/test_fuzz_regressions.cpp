// Every input the fuzzers found a fault with (tests/fuzz/regressions/NAME/),
// through the same check as fuzz_NAME: the reader gives a valid object or a
// hairlod::Error, and nothing else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz_targets.h"

namespace fs = std::filesystem;

TEST(FuzzRegressions, EveryCommittedInputGivesAnObjectOrAnError) {
  const fs::path root = fs::path(HAIRLOD_SOURCE_DIR) / "tests/fuzz/regressions";
  ASSERT_TRUE(fs::is_directory(root)) << root;
  int inputs = 0;
  for (const auto& dir : fs::directory_iterator(root)) {
    if (!dir.is_directory()) continue;
    const auto* target = hairlod::fuzz::find_target(dir.path().filename().string());
    ASSERT_NE(target, nullptr) << dir.path() << " names no fuzz target";
    for (const auto& e : fs::directory_iterator(dir.path())) {
      std::ifstream in(e.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_NO_THROW(target->check(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) << e.path();
      ++inputs;
    }
  }
  std::printf("%d committed fuzz inputs\n", inputs);
}
