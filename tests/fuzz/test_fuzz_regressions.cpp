// Every input the fuzzers found a fault with (tests/fuzz/regressions/NAME/),
// through the same check as fuzz_NAME: the reader gives a valid object or a
// hairlod::Error, and nothing else. Each input runs in a child process
// under the fuzzers' allocation cap (1 GiB more address space than the
// child starts with; under AddressSanitizer, its max_allocation_size_mb), so
// a reader that allocates what a header claims fails here as it did there.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"
#include "fuzz_targets.h"
#include "support/sanitizers.h"

namespace fs = std::filesystem;

namespace {

// The child's exit status: 0 an object or an Error, 1 another exception, else the signal's.
int run_in_child(const hairlod::fuzz::FuzzTarget& target, const std::string& bytes) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (!hairlod::test::kAddressSanitizer) {
      rlimit cap{};
      getrlimit(RLIMIT_AS, &cap);
      std::ifstream status("/proc/self/statm");
      unsigned long pages = 0;
      status >> pages;
      const rlim_t limit = rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE)) + (rlim_t(1) << 30);
      cap.rlim_cur = limit;
      setrlimit(RLIMIT_AS, &cap);
    }
    try {
      target.check(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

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
      EXPECT_EQ(run_in_child(*target, bytes), 0) << e.path() << ": another exception (1) or a signal (128 + N)";
      ++inputs;
    }
  }
  EXPECT_GE(inputs, 9) << "the committed finds are gone";
  std::printf("%d committed fuzz inputs\n", inputs);
}
