#pragma once
// Where tests find real data. Never skipped: a missing file is a failure that
// says where the data was looked for and how to point at it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace hairlod::test {

inline std::filesystem::path env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::filesystem::path(v) : std::filesystem::path(fallback);
}

// ../shared/assets beside the checkout, or $HAIRLOD_ASSETS.
inline std::filesystem::path shared_assets() { return env_or("HAIRLOD_ASSETS", HAIRLOD_ASSETS_DEFAULT); }
// Debian's assimp-testmodels, or $HAIRLOD_ASSIMP_MODELS.
inline std::filesystem::path assimp_models() { return env_or("HAIRLOD_ASSIMP_MODELS", HAIRLOD_ASSIMP_MODELS_DEFAULT); }
inline std::filesystem::path synthetic_head_obj() { return HAIRLOD_SYNTHETIC_HEAD_OBJ; }

inline std::filesystem::path lee_perry_smith() { return shared_assets() / "heads/lee_perry_smith.obj"; }
inline std::filesystem::path human_zae() { return assimp_models() / "Collada/human.zae"; }
// The CT-captured head of the bangs groom (+X up, -Y front, millimetres) and the groom itself.
inline std::filesystem::path bangs_head() { return shared_assets() / "grooms/Bangs_head.ply"; }
inline std::filesystem::path bangs_groom() { return shared_assets() / "grooms/Bangs_100.hair"; }

// ASSERT_TRUE(have(path)) fails with a message naming the path and the fix.
inline ::testing::AssertionResult have(const std::filesystem::path& path) {
  if (std::filesystem::exists(path)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "test data missing: " << path
         << " (the scan comes from ../shared/assets, override with HAIRLOD_ASSETS; "
            "Debian models from package assimp-testmodels, override with HAIRLOD_ASSIMP_MODELS)";
}

// A fresh folder for this test alone (ctest runs tests in parallel processes).
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "no_test";
  auto dir = std::filesystem::temp_directory_path() / ("hairlod_test_" + test + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace hairlod::test
