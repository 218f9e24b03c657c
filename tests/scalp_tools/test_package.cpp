// The package: head.glb read back with tinygltf, and manifest.json's keys.
#include "scalp_tools/package.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <fstream>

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
}
