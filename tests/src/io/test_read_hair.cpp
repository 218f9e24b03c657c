// The HAIR reader: the real groom's counts, and bad files refused with the file named.
#include "io/read_hair.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "core/error.h"
#include "support/test_paths.h"

using namespace hairlod;

namespace {

// A 128-byte header with these counts and arrays, then `extra` bytes of zeros.
std::filesystem::path hair_file(const std::string& name, std::uint32_t hairs, std::uint32_t points,
                                std::uint32_t arrays, size_t extra, const char* magic = "HAIR") {
  const auto path = test::temp_dir("hair") / name;
  std::vector<char> bytes(128 + extra, 0);
  std::memcpy(bytes.data(), magic, 4);
  std::memcpy(bytes.data() + 4, &hairs, 4);
  std::memcpy(bytes.data() + 8, &points, 4);
  std::memcpy(bytes.data() + 12, &arrays, 4);
  const std::uint32_t default_segments = 1;
  std::memcpy(bytes.data() + 16, &default_segments, 4);
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

void expect_refused(const std::filesystem::path& path, const std::string& words) {
  try {
    read_hair(path);
    ADD_FAILURE() << path << ": no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ReadHair, TheBangsGroomHasItsStatedCounts) {
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const HairStrands g = read_hair(test::bangs_groom());
  EXPECT_EQ(g.size(), 100u);
  EXPECT_EQ(g.points.size(), 1165u);
  for (size_t s = 0; s < g.size(); ++s) {
    const int n = g.first_point[s + 1] - g.first_point[s];
    EXPECT_GE(n, 5);
    EXPECT_LE(n, 21);
  }
}

TEST(ReadHair, DefaultSegmentsWithoutASegmentArray) {
  // Two strands of the default one segment: four points, no segment array.
  const HairStrands g = read_hair(hair_file("default.hair", 2, 4, 2, 4 * 12));
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g.first_point[1], 2);
}

TEST(ReadHair, BadFilesAreRefusedNamingTheFile) {
  expect_refused(hair_file("magic.hair", 1, 2, 2, 24, "HAIX"), "not a HAIR file");
  expect_refused(hair_file("huge.hair", 1, 4000000000u, 2, 24), "more than its");
  expect_refused(hair_file("nopoints.hair", 1, 2, 1, 26), "no point array");
  expect_refused(hair_file("segments.hair", 3, 2, 2, 24), "segment counts need more points");
  expect_refused(test::temp_dir("hair") / "missing.hair", "cannot open");
}
