// The package's readers beside read_glb: a package written as raw GL buffers
// alone (--format gl) reads back to the same head, scalp and roots as its
// head.glb; a layout that names a path, a cut .bin, an index past the
// vertices, or a root off the scalp is refused naming the file; and the
// manifest's frame as preprocess --frame-from and the groom binding take it.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "gl/package_format.h"
#include "gl/read_gl_raw.h"
#include "gl/read_manifest.h"
#include "gl/read_package.h"
#include "scalp_tools/package.h"
#include "support/test_paths.h"

using namespace hairlod;
namespace fs = std::filesystem;

namespace {

// The synthetic head preprocessed once, written as glb + raw and as raw alone.
struct Written {
  fs::path both, raw_only;
};
const Written& written() {
  static const Written w = [] {
    PreprocessRequest req;
    req.import.path = test::synthetic_head_obj();
    req.roots.count = 300;
    const PreprocessResult r = preprocess(req);
    const fs::path dir = test::temp_dir("packages");
    Written out{dir / "both", dir / "raw_only"};
    write_package(out.both, r, manifest_json(req, r), {.glb = true, .gl_raw = true});
    write_package(out.raw_only, r, manifest_json(req, r), {.glb = false, .gl_raw = true});
    return out;
  }();
  return w;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// raw_only's layout, edited by `edit`, in a folder of its own beside its .bin (cut to `bin_bytes`).
fs::path edited_layout(const std::string& name, const std::function<void(nlohmann::json&)>& edit, size_t bin_bytes = SIZE_MAX) {
  const fs::path dir = test::temp_dir(name);
  nlohmann::json layout = nlohmann::json::parse(slurp(written().raw_only / package_format::kRawLayoutFile));
  edit(layout);
  std::ofstream(dir / package_format::kRawLayoutFile) << layout.dump();
  const std::string bin = slurp(written().raw_only / package_format::kRawFile);
  std::ofstream(dir / package_format::kRawFile, std::ios::binary) << bin.substr(0, std::min(bin.size(), bin_bytes));
  return dir;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(PackageReaders, ARawOnlyPackageReadsAsItsGlb) {
  ASSERT_FALSE(fs::exists(written().raw_only / package_format::kGlbFile));
  const Package glb = read_package(written().both), raw = read_package(written().raw_only);
  ASSERT_EQ(raw.head.vertices.size(), glb.head.vertices.size());
  ASSERT_GT(raw.roots.size(), 250u);
  EXPECT_EQ(raw.head.faces, glb.head.faces);
  EXPECT_EQ(raw.scalp.faces, glb.scalp.faces);
  EXPECT_EQ(raw.roots.face, glb.roots.face);
  for (size_t v = 0; v < glb.head.vertices.size(); ++v) ASSERT_EQ(raw.head.vertices[v], glb.head.vertices[v]) << v;
  for (size_t r = 0; r < glb.roots.size(); ++r) ASSERT_EQ(raw.roots.position[r], glb.roots.position[r]) << r;
}

TEST(PackageReaders, ABadLayoutIsRefusedNamingTheProblem) {
  EXPECT_NE(error_of([] { read_gl_raw(edited_layout("path", [](auto& j) { j["bin"] = "../head.bin"; }) / package_format::kRawLayoutFile); })
                .find("not a path"), std::string::npos);
  EXPECT_NE(error_of([] { read_gl_raw(edited_layout("cut", [](auto&) {}, 1000) / package_format::kRawLayoutFile); })
                .find("not the layout's byte_length"), std::string::npos);
  EXPECT_NE(error_of([] {
              read_gl_raw(edited_layout("stride", [](auto& j) { j["primitives"][0]["vertices"]["stride"] = 6; }) /
                          package_format::kRawLayoutFile);
            }).find("whole floats"), std::string::npos);
  // An index past the vertices: the head's index count kept, its vertex count and size cut by one vertex.
  EXPECT_NE(error_of([] {
              read_gl_raw(edited_layout("index", [](auto& j) {
                auto& v = j["primitives"][0]["vertices"];
                v["count"] = v["count"].template get<size_t>() - 1;
                v["size"] = v["size"].template get<size_t>() - v["stride"].template get<size_t>();
              }) / package_format::kRawLayoutFile);
            }).find("is not below the vertex count"), std::string::npos);
  EXPECT_NE(error_of([] { read_gl_raw(edited_layout("mode", [](auto& j) { j["primitives"][1]["mode_enum"] = 2; }) / package_format::kRawLayoutFile); })
                .find("GL_LINE_LOOP"), std::string::npos);
}

TEST(PackageReaders, ARootOffTheScalpIsRefused) {
  // The scalp's primitive cut to its first triangle: the roots' _FACE now points past it.
  const fs::path dir = edited_layout("root_face", [](auto& j) {
    for (auto& p : j["primitives"])
      if (p["name"] == package_format::kScalp) p["indices"]["count"] = 3, p["indices"]["size"] = 3 * (p["indices"]["type_enum"] == 0x1403 ? 2 : 4);
  });
  EXPECT_NE(error_of([&] { read_package(dir); }).find("_FACE is not one of the scalp's 1 faces"), std::string::npos);
}

TEST(PackageReaders, TheManifestsFrameAndUnit) {
  const ManifestFrame m = read_manifest_frame(written().both / package_format::kManifestFile);
  EXPECT_TRUE(m.head_from_file.allFinite());
  EXPECT_GT(std::abs(m.head_from_file.determinant()), 0);
  const fs::path dir = test::temp_dir("manifests");
  std::ofstream(dir / "singular.json") << R"({"frame": {"head_from_file": [[1,0,0],[1,0,0],[0,0,1]]}})";
  std::ofstream(dir / "strings.json") << R"({"frame": {"head_from_file": [["1",0,0],[0,1,0],[0,0,1]]}})";
  std::ofstream(dir / "cm.json") << R"({"frame": {"head_from_file": [[0.01,0,0],[0,0.01,0],[0,0,0.01]]}, "source": {"units": "cm"}})";
  std::ofstream(dir / "text.json") << "{\"frame\": ";
  EXPECT_NE(error_of([&] { read_manifest_frame(dir / "singular.json"); }).find("singular"), std::string::npos);
  EXPECT_NE(error_of([&] { read_manifest_frame(dir / "strings.json"); }).find("other than a number"), std::string::npos);
  EXPECT_NE(error_of([&] { read_manifest_frame(dir / "text.json"); }).find("not JSON"), std::string::npos);
  const ManifestFrame cm = read_manifest_frame(dir / "cm.json");
  ASSERT_TRUE(cm.units.has_value());
  EXPECT_EQ(*cm.units, LengthUnit::cm);
  EXPECT_DOUBLE_EQ(cm.head_from_file(1, 1), 0.01);
}
