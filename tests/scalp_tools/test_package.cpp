// The package: head.glb read back with tinygltf, and manifest.json's keys.
#include "scalp_tools/package.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/error.h"
#include "gl/read_glb.h"
#include "gl/tiny_gltf.h"
#include "support/test_paths.h"

using namespace hairlod;

TEST(Package, GlbHoldsHeadScalpAndRootsAndTheManifestHasEveryKey) {
  PreprocessRequest req;
  req.import.path = test::synthetic_head_obj();
  req.roots.count = 5000;
  const PreprocessResult r = preprocess(req);
  const nlohmann::json manifest = manifest_json(req, r);
  const auto dir = test::temp_dir("package") / "pkg";
  write_package(dir, r, manifest);

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, (dir / "head.glb").string())) << err;
  ASSERT_EQ(model.meshes.size(), 3u);
  auto primitive = [&](const std::string& name) -> const tinygltf::Primitive& {
    for (const auto& m : model.meshes)
      if (m.name == name) return m.primitives.at(0);
    throw std::runtime_error("no mesh " + name);
  };
  const auto& head = primitive("head");
  const auto& scalp = primitive("scalp");
  const auto& roots = primitive("roots");
  EXPECT_EQ(head.mode, TINYGLTF_MODE_TRIANGLES);
  EXPECT_EQ(scalp.mode, TINYGLTF_MODE_TRIANGLES);
  EXPECT_EQ(roots.mode, TINYGLTF_MODE_POINTS);
  EXPECT_EQ(model.accessors[head.indices].count, 3 * r.imported.mesh.faces.size());
  EXPECT_EQ(model.accessors[scalp.indices].count, 3 * r.remeshed.mesh.faces.size());
  for (const char* a : {"POSITION", "NORMAL", "TANGENT", "_FACE", "_BARYCENTRIC"})
    ASSERT_TRUE(roots.attributes.count(a)) << a;
  const auto& pos = model.accessors[roots.attributes.at("POSITION")];
  EXPECT_EQ(pos.count, r.roots.size());
  EXPECT_EQ(pos.minValues.size(), 3u);
  // The first root's position, read back from the interleaved buffer.
  const auto& view = model.bufferViews[pos.bufferView];
  const float* first = reinterpret_cast<const float*>(model.buffers[view.buffer].data.data() + view.byteOffset + pos.byteOffset);
  EXPECT_NEAR(first[0], r.roots.position[0].x(), 1e-6);
  EXPECT_NEAR(first[2], r.roots.position[0].z(), 1e-6);
  EXPECT_EQ(view.byteStride, 14 * sizeof(float));

  std::ifstream in(dir / "manifest.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m["units"], "m");
  for (const char* k : {"frame", "source", "head", "scalp", "roots", "params", "timings_s"}) EXPECT_TRUE(m.contains(k)) << k;
  EXPECT_EQ(m["source"]["sha256"].get<std::string>().size(), 64u);
  for (const char* k : {"faces", "area_m2", "boundary_loops", "hausdorff_m", "min_angle_deg", "input_min_angle_deg", "radius_ratio"})
    EXPECT_TRUE(m["scalp"].contains(k)) << k;
  for (const char* k : {"min", "p5", "median"}) EXPECT_TRUE(m["scalp"]["min_angle_deg"].contains(k)) << k;
  for (const char* k : {"count", "scheme", "levels", "nn_cv", "clark_evans", "min_dist_ratio"}) EXPECT_TRUE(m["roots"].contains(k)) << k;
  EXPECT_EQ(m["roots"]["count"], r.roots.size());
  EXPECT_EQ(m["head"]["faces"], r.imported.mesh.faces.size());
}

TEST(Package, RewritingReplacesThePackageWhole) {
  const auto dir = test::temp_dir("package_replace") / "pkg";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "manifest.json") << "{}";  // an older package's, with a file the new one has not
  std::ofstream(dir / "stale.txt") << "old";
  PreprocessRequest req;
  req.import.path = test::synthetic_head_obj();
  req.roots.count = 100;
  req.remesh_enabled = false;
  const PreprocessResult r = preprocess(req);
  write_package(dir, r, manifest_json(req, r));
  EXPECT_FALSE(std::filesystem::exists(dir / "stale.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "head.glb"));
  for (const auto& e : std::filesystem::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();

  // A folder of the user's own (no package file in it) is refused and left as it was.
  const auto theirs = test::temp_dir("package_theirs") / "photos";
  std::filesystem::create_directories(theirs);
  std::ofstream(theirs / "holiday.jpg") << "mine";
  try {
    write_package(theirs, r, manifest_json(req, r));
    ADD_FAILURE() << "a folder that is not a package was replaced";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a package"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::exists(theirs / "holiday.jpg"));
  EXPECT_FALSE(std::filesystem::exists(theirs / "head.glb"));
}

TEST(Package, RawGlExportHoldsTheSameBuffersAsTheGlb) {
  PreprocessRequest req;
  req.import.path = test::synthetic_head_obj();
  req.roots.count = 500;
  req.remesh_enabled = false;
  const PreprocessResult r = preprocess(req);
  const auto dir = test::temp_dir("package_gl") / "pkg";
  write_package(dir, r, manifest_json(req, r), PackageFormats{true, true});
  std::ifstream lin(dir / "head_layout.json");
  const nlohmann::json layout = nlohmann::json::parse(lin);
  std::ifstream bin_in(dir / "head.bin", std::ios::binary);
  const std::string bin((std::istreambuf_iterator<char>(bin_in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bin.size(), layout["byte_length"].get<size_t>());
  const std::vector<GlPrimitive> from_glb = read_glb(dir / "head.glb");
  ASSERT_EQ(layout["primitives"].size(), from_glb.size());
  for (size_t i = 0; i < from_glb.size(); ++i) {
    const auto& j = layout["primitives"][i];
    const GlPrimitive& g = from_glb[i];
    EXPECT_EQ(j["name"], g.name);
    EXPECT_EQ(j["mode_enum"], static_cast<int>(g.mode));
    const auto& v = j["vertices"];
    ASSERT_EQ(v["count"].get<size_t>(), g.vertex_count());
    ASSERT_EQ(v["stride"].get<size_t>(), g.stride);
    // read_glb puts POSITION first and the rest by name, as the writer did for the head and scalp.
    const float* raw = reinterpret_cast<const float*>(bin.data() + v["offset"].get<size_t>());
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(raw[k], g.vertices[k]) << g.name;
    if (j.contains("indices")) {
      EXPECT_EQ(j["indices"]["count"].get<size_t>(), g.indices.size());
      EXPECT_EQ(j["indices"]["type"], g.vertex_count() < 65535 ? "GL_UNSIGNED_SHORT" : "GL_UNSIGNED_INT");
      const auto* idx16 = reinterpret_cast<const uint16_t*>(bin.data() + j["indices"]["offset"].get<size_t>());
      if (j["indices"]["type"] == "GL_UNSIGNED_SHORT") {
        EXPECT_EQ(idx16[5], g.indices[5]);
      }
    }
  }
}
