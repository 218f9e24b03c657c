// Generated hair textures, and a textured, bump-mapped card through the glb
// writer checked by the Khronos validator (the clusters and strips of the LOD
// issue will be such cards).
#include "gl/hair_textures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "gl/read_glb.h"
#include "gl/write_glb.h"
#include "support/test_paths.h"

using namespace hairlod;

TEST(HairTextures, ThirtyStrandsAcrossAndUnitNormals) {
  const HairTextures t = make_hair_textures();
  ASSERT_EQ(t.base_colour.width, 256);
  // Strands: count the opaque runs along a row in the middle.
  const int y = t.base_colour.height / 2;
  int runs = 0;
  bool in = false;
  for (int x = 0; x < t.base_colour.width; ++x) {
    const bool opaque = t.base_colour.pixels[(static_cast<size_t>(y) * t.base_colour.width + x) * 4 + 3] > 128;
    runs += opaque && !in;
    in = opaque;
  }
  EXPECT_GE(runs, 20);
  EXPECT_LE(runs, 32);
  for (size_t i = 0; i < t.normal.pixels.size(); i += 4 * 97) {
    double n[3];
    for (int k = 0; k < 3; ++k) n[k] = t.normal.pixels[i + k] / 255.0 * 2 - 1;
    ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 0.02);
    ASSERT_GT(n[2], 0.5);  // facing out of the surface
  }
}

TEST(HairTextures, TexturedCardIsValidGltf) {
  const HairTextures t = make_hair_textures();
  PrimitiveBuilder b("card", GlMode::triangles);
  b.attribute("POSITION", 3).attribute("NORMAL", 3).attribute("TANGENT", 4).attribute("TEXCOORD_0", 2);
  const int rows = 10;
  std::vector<uint32_t> idx;
  for (int r = 0; r <= rows; ++r)
    for (int side = 0; side < 2; ++side) {
      const float v = float(r) / rows, u = float(side);
      b.vertex({0.02f * u - 0.01f, -0.3f * v, 0.1f, 0, 0, 1, 1, 0, 0, 1, u, v});
    }
  for (uint32_t r = 0; r < rows; ++r) {
    const uint32_t a = 2 * r, c = a + 2;
    idx.insert(idx.end(), {a, a + 1, c + 1, a, c + 1, c});
  }
  GlPrimitive card = b.finish(idx);
  card.base_colour_texture = t.base_colour;
  card.normal_texture = t.normal;
  const auto path = test::temp_dir("textures") / "card.glb";
  write_glb(path, {card});
  EXPECT_EQ(read_glb(path).at(0).name, "card");
  const std::string cmd = std::string("node ") + HAIRLOD_VALIDATE_GLTF_JS + " " + HAIRLOD_GLTF_VALIDATOR_DIR + " " +
                          path.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "validator found errors or warnings (see output above): " << cmd;
}
