// Renders the scan's package and checks the pictures, not only that files exist.
#include "render/render_scene.h"

#include <map>

#include "core/error.h"

#include <gtest/gtest.h>

#include "gl/read_glb.h"
#include "render/offscreen_gl.h"
#include "scalp_tools/package.h"
#include "support/test_paths.h"

using namespace hairlod;

namespace {

enum class Pixel { background, skin, hair };

// Lighting scales all channels alike, so the blue/red ratio tells the
// material: skin (0.85, 0.68, 0.58) 0.68, scalp (0.35, 0.22, 0.12) 0.34,
// roots (0.30, 0.15, 0.06) 0.20.
Pixel classify(const uint8_t* p) {
  if (p[0] > 245 && p[1] > 245 && p[2] > 245) return Pixel::background;
  return p[2] < 0.5 * p[0] ? Pixel::hair : Pixel::skin;
}

struct Shares {
  double head = 0;        // of the frame
  double hair = 0;        // of the head's pixels
  double hair_lower = 0;  // of the lower half's head pixels
};

Shares measure(const RgbaImage& img) {
  long long head = 0, hair = 0, lower_head = 0, lower_hair = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Pixel c = classify(&img.pixels[(static_cast<size_t>(y) * img.width + x) * 4]);
      if (c == Pixel::background) continue;
      ++head;
      hair += c == Pixel::hair;
      if (y >= img.height / 2) ++lower_head, lower_hair += c == Pixel::hair;
    }
  return {double(head) / (img.width * img.height), head ? double(hair) / head : 0,
          lower_head ? double(lower_hair) / lower_head : 0};
}

}  // namespace

TEST(RenderScene, ScanPackageLooksRightFromEverySide) {
  ASSERT_TRUE(test::have(test::lee_perry_smith()));
  PreprocessRequest req;
  req.import.path = test::lee_perry_smith();
  req.roots.count = 20000;
  const PreprocessResult r = preprocess(req);
  const auto dir = test::temp_dir("render") / "pkg";
  write_package(dir, r, manifest_json(req, r));
  const std::vector<GlPrimitive> prims = read_glb(dir / "head.glb");

  const OffscreenGl gl;
  std::map<std::string, Shares> s;
  for (const char* name : {"front", "back", "side", "top"}) {
    RenderRequest rr;
    ASSERT_TRUE(parse_view(name, rr.view));
    rr.width = rr.height = 200;
    const RgbaImage img = render_scene(prims, rr);
    write_png(dir.parent_path() / (std::string(name) + ".png"), img);
    s[name] = measure(img);
    std::printf("%s: head %.1f%% of frame, hair %.1f%% of head, hair %.1f%% of the lower half's head\n", name,
                100 * s[name].head, 100 * s[name].hair, 100 * s[name].hair_lower);
    EXPECT_GT(s[name].head, 0.10) << name;
    EXPECT_LT(s[name].head, 0.90) << name;
  }
  EXPECT_GT(s["top"].hair, 0.6);    // seen from above the scalp covers most of the head
  EXPECT_GT(s["back"].hair, 0.25);
  EXPECT_LT(s["front"].hair_lower, 0.01);  // no hair on the face or the neck
  EXPECT_GT(s["front"].hair, 0.02);        // but some on the forehead's top
}

TEST(RenderScene, RefusesABadSize) {
  const OffscreenGl gl;
  RenderRequest rr;
  rr.width = 0;
  EXPECT_THROW(render_scene({}, rr), Error);
  rr.width = 100000, rr.height = 100;
  EXPECT_THROW(render_scene({}, rr), Error);
}
