// The groom readers and the HAIR writer: the real groom's counts, its points
// through HAIR and USC .data files and back bit for bit, and every bad file
// (truncated, counts that do not match its size, NaN points, 0 strands, a
// header claiming 10^9 strands) refused with the file named, before anything
// of the claimed size is allocated.
#include "io/read_hair.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "core/error.h"
#include "io/read_groom.h"
#include "io/read_usc_hair.h"
#include "io/write_hair.h"
#include "support/sanitizers.h"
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
    read_groom(path);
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
  expect_refused(hair_file("huge.hair", 1, 4000000000u, 2, 24), "but the file has");
  expect_refused(hair_file("nopoints.hair", 1, 2, 1, 26), "no point array");
  expect_refused(hair_file("segments.hair", 3, 2, 2, 24), "declares 3 strands but only 2 points");
  expect_refused(test::temp_dir("hair") / "missing.hair", "cannot open");
}

namespace {

std::vector<char> bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path with_bytes(const std::string& name, const std::vector<char>& bytes) {
  const auto path = test::temp_dir("hair") / name;
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

std::vector<Eigen::Vector3f> as_float(const HairStrands& g) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : g.points) out.push_back(p.cast<float>());
  return out;
}

std::vector<int> counts_of(const HairStrands& g) {
  std::vector<int> out;
  for (size_t s = 0; s < g.size(); ++s) out.push_back(g.count(s));
  return out;
}

// The groom as USC-HairSalon writes it: int32 count, per strand int32 n and n xyz.
std::vector<char> usc_bytes(const HairStrands& g) {
  std::vector<char> out;
  const auto put = [&](const auto& v) {
    const char* b = reinterpret_cast<const char*>(&v);
    out.insert(out.end(), b, b + sizeof v);
  };
  put(std::int32_t(g.size()));
  for (size_t s = 0; s < g.size(); ++s) {
    put(std::int32_t(g.count(s)));
    for (int p = g.first_point[s]; p < g.first_point[s + 1]; ++p)
      for (int c = 0; c < 3; ++c) put(float(g.points[p][c]));
  }
  return out;
}

}  // namespace

TEST(GroomFiles, BangsThroughHairAndUscFilesComesBackBitForBit) {
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const HairStrands g = read_hair(test::bangs_groom());
  const auto hair = test::temp_dir("hair") / "bangs_again.hair";
  write_hair(hair, counts_of(g), as_float(g), "round trip");
  const HairStrands h = read_groom(hair);
  ASSERT_EQ(h.first_point, g.first_point);
  EXPECT_EQ(h.points, g.points);
  const HairStrands u = read_groom(with_bytes("bangs.data", usc_bytes(g)));
  ASSERT_EQ(u.first_point, g.first_point);
  EXPECT_EQ(u.points, g.points);
}

TEST(GroomFiles, EveryBadGroomIsRefusedNamingTheProblem) {
  ASSERT_TRUE(test::have(test::bangs_groom()));
  const std::vector<char> good = bytes_of(test::bangs_groom());
  const HairStrands g = read_hair(test::bangs_groom());
  // HAIR: truncated, a byte too many, a point made NaN, 0 strands, 10^9 strands.
  expect_refused(with_bytes("cut.hair", {good.begin(), good.end() - 7}), "truncated");
  std::vector<char> longer = good;
  longer.push_back(0);
  expect_refused(with_bytes("long.hair", longer), "trailing bytes");
  std::vector<char> nan = good;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + nan.size() - 8, &q, 4);
  expect_refused(with_bytes("nan.hair", nan), "not finite");
  expect_refused(hair_file("none.hair", 0, 0, 3, 0), "0 strands");
  std::vector<char> billion = good;
  const std::uint32_t many = 1000000000u;
  std::memcpy(billion.data() + 4, &many, 4);
  expect_refused(with_bytes("billion.hair", billion), "1000000000 strands");
  // A segment array whose counts need fewer points than the header's.
  std::vector<char> fewer = good;
  std::uint16_t first;
  std::memcpy(&first, fewer.data() + 128, 2);
  first = std::uint16_t(first - 1);
  std::memcpy(fewer.data() + 128, &first, 2);
  expect_refused(with_bytes("fewer.hair", fewer), "add up to");
  // USC .data: the same faults.
  const std::vector<char> usc = usc_bytes(g);
  expect_refused(with_bytes("cut.data", {usc.begin(), usc.end() - 5}), "truncated");
  std::vector<char> usc_long = usc;
  usc_long.insert(usc_long.end(), 4, 0);
  expect_refused(with_bytes("long.data", usc_long), "after its last strand");
  std::vector<char> usc_nan = usc;
  std::memcpy(usc_nan.data() + 8, &q, 4);
  expect_refused(with_bytes("nan.data", usc_nan), "not finite");
  std::vector<char> usc_none(4, 0);
  expect_refused(with_bytes("none.data", usc_none), "0 strands");
  std::vector<char> usc_billion = usc;
  const std::int32_t many_s = 1000000000;
  std::memcpy(usc_billion.data(), &many_s, 4);
  expect_refused(with_bytes("billion.data", usc_billion), "more than its");
  std::vector<char> usc_strand = usc;  // the first strand claims 10^9 points
  std::memcpy(usc_strand.data() + 4, &many_s, 4);
  expect_refused(with_bytes("strand.data", usc_strand), "more than the");
  expect_refused(with_bytes("bangs.ply", good), "not a groom format");
}

// The 10^9-strand headers are refused by a process that may not map more than
// 256 MiB: they allocate nothing of the claimed size (12 GB of points) first.
TEST(GroomFiles, AHugeHeaderIsRefusedWithinASmallAddressSpace) {
  ASSERT_TRUE(test::have(test::bangs_groom()));
  std::vector<char> billion = bytes_of(test::bangs_groom());
  const std::uint32_t many = 1000000000u;
  std::memcpy(billion.data() + 4, &many, 4);
  std::memcpy(billion.data() + 8, &many, 4);
  const auto hair = with_bytes("billion_points.hair", billion);
  std::vector<char> usc(4 + 4 + 12, 0);
  std::memcpy(usc.data(), &many, 4);
  const auto data = with_bytes("billion_points.data", usc);
  for (const auto& path : {hair, data}) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const rlimit cap{256u << 20, 256u << 20};
      if (!test::kAddressSanitizer) setrlimit(RLIMIT_AS, &cap);  // ASan: its max_allocation_size_mb
      int code = 3;
      try {
        read_groom(path);
      } catch (const Error&) {
        code = 0;
      } catch (...) {
        code = 4;  // std::bad_alloc: it tried
      }
      _exit(code);
    }
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << path << ": status " << status;
  }
}
