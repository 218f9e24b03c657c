// Outputs appear whole or not at all: a file written piece by piece is
// under a temporary name until committed, and one never committed (an
// exception mid-run) leaves neither it nor the temporary behind, nor
// disturbs the previous output.
#include "io/atomic_write.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "support/test_paths.h"

using namespace hairlod;

namespace {

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(AtomicFile, AppearsOnlyWhenCommitted) {
  const std::filesystem::path dir = test::temp_dir("atomic"), path = dir / "sub" / "frames.bin";
  {
    AtomicFile f(path);
    f.write("abc");
    f.write("de");
    EXPECT_EQ(f.size(), 5u);
    EXPECT_FALSE(std::filesystem::exists(path));
    f.commit();
  }
  EXPECT_EQ(contents(path), "abcde");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "sub"), {}), 1) << "a temporary was left";
}

TEST(AtomicFile, AnUncommittedFileLeavesThePreviousOutputAndNoTemporary) {
  const std::filesystem::path dir = test::temp_dir("atomic"), path = dir / "frames.bin";
  write_file_atomically(path, "previous");
  try {
    AtomicFile f(path);
    f.write("half of a new run");
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(contents(path), "previous");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "a temporary was left";
}

TEST(AtomicFile, FilesThatGoTogetherAreAllReplacedOrNone) {
  const std::filesystem::path dir = test::temp_dir("atomic_group");
  write_files_atomically({{dir / "table.csv", "old table"}, {dir / "summary.json", "old summary"}});
  std::ofstream(dir / "not_a_folder") << "a file where the third file's folder would be";
  EXPECT_THROW(write_files_atomically({{dir / "table.csv", "new table"}, {dir / "summary.json", "new summary"},
                                       {dir / "not_a_folder" / "plot.png", "png"}}),
               Error);
  EXPECT_EQ(contents(dir / "table.csv"), "old table");
  EXPECT_EQ(contents(dir / "summary.json"), "old summary");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 3) << "a temporary was left";
  write_files_atomically({{dir / "table.csv", "new table"}, {dir / "summary.json", "new summary"}});
  EXPECT_EQ(contents(dir / "table.csv"), "new table");
  EXPECT_EQ(contents(dir / "summary.json"), "new summary");
}
