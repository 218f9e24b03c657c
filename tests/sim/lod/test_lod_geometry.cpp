// The levels drawn from one base skeleton per segment, the scene's camera
// path and level choice, and the pictures' referee (image_error) and labels.
#include "sim/lod/lod_geometry.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "core/error.h"
#include "render/bitmap_text.h"
#include "render/image_error.h"
#include "render/offscreen_gl.h"
#include "render/render_scene.h"
#include "sim/lod/hair_geometry.h"
#include "sim/lod/hair_view.h"

using namespace hairlod;
using Eigen::Vector3f;

namespace {

// A skeleton hanging straight down from (x0, 0, z0), n masses 5 mm apart.
std::vector<Vector3f> hanging(float x0, float z0, int n) {
  std::vector<Vector3f> x;
  for (int k = 0; k < n; ++k) x.emplace_back(x0, -0.005f * float(k), z0);
  return x;
}

RgbaImage blank(int w, int h) {
  RgbaImage img;
  img.width = w, img.height = h;
  img.pixels.assign(size_t(w) * size_t(h) * 4, 255);
  return img;
}

}  // namespace

// The paper's cluster from one skeleton: three identical copies 120 degrees
// apart around it, so the cylinder through them is centred on the skeleton
// with the chosen radius at the root and half of it at the tip.
TEST(LodGeometry, ClusterCopiesSurroundTheSkeleton) {
  const std::vector<Vector3f> x = hanging(0.1f, 0.0f, 20);
  std::vector<Vector3f> a, b, c;
  cluster_skeletons(x.data(), 20, Vector3f::Zero(), 0.004f, a, b, c);
  for (int k : {0, 19}) {
    const float r = k == 0 ? 0.004f : 0.002f;
    for (const auto* copy : {&a, &b, &c}) EXPECT_NEAR(((*copy)[size_t(k)] - x[size_t(k)]).norm(), r, 1e-6f);
    EXPECT_NEAR(((a[size_t(k)] + b[size_t(k)] + c[size_t(k)]) / 3 - x[size_t(k)]).norm(), 0.f, 1e-6f);
    EXPECT_NEAR((a[size_t(k)] - b[size_t(k)]).norm(), r * std::sqrt(3.f), 1e-6f);  // equilateral
  }
  // "Behind" is towards the head's centre.
  EXPECT_LT(c[0].x(), x[0].x());
}

TEST(LodGeometry, EachSegmentIsBuiltAtItsLevel) {
  std::vector<Vector3f> x;
  for (int s = 0; s < 3; ++s) {
    const auto one = hanging(0.1f, 0.01f * float(s), 10);
    x.insert(x.end(), one.begin(), one.end());
  }
  const LodGeometry lod(10, 1, LodStyle{});
  LodCounts counts;
  const auto prims = lod.build(x, {HairLevel::strands, HairLevel::clusters, HairLevel::strips}, Vector3f::Zero(), &counts);
  ASSERT_EQ(prims.size(), 3u);
  EXPECT_EQ(prims[0].name, "strands");
  EXPECT_EQ(prims[1].name, "clusters");
  EXPECT_EQ(prims[2].name, "strips");
  EXPECT_EQ(counts.strands, 1);
  EXPECT_EQ(counts.clusters, 1);
  EXPECT_EQ(counts.strips, 1);
  EXPECT_EQ(counts.lines, 9u);
  EXPECT_TRUE(prims[1].base_colour_texture && prims[2].normal_texture);
  // All strands: one primitive, no surfaces.
  const auto strands = lod.build(x, std::vector<HairLevel>(3, HairLevel::strands), Vector3f::Zero(), &counts);
  EXPECT_EQ(strands.size(), 1u);
  EXPECT_EQ(counts.lines, 27u);
}

TEST(HairView, CameraMovesLinearlyBetweenKeysAndHoldsOutside) {
  RenderSpec r;
  EXPECT_FALSE(scene_camera(r, 0.5));
  r.camera = {{1.0, {0, 0, 1}, {0, 0, 0}}, {3.0, {0, 0, 5}, {0, 1, 0}}};
  EXPECT_NEAR((scene_camera(r, 0.0)->eye - Vector3f(0, 0, 1)).norm(), 0, 1e-6);
  EXPECT_NEAR((scene_camera(r, 2.0)->eye - Vector3f(0, 0, 3)).norm(), 0, 1e-6);
  EXPECT_NEAR((scene_camera(r, 2.0)->target - Vector3f(0, 0.5f, 0)).norm(), 0, 1e-6);
  EXPECT_NEAR((scene_camera(r, 9.0)->eye - Vector3f(0, 0, 5)).norm(), 0, 1e-6);
}

TEST(HairView, LevelsFollowDistanceOrAreFixed) {
  RenderSpec r;  // strands to 1.5 m, clusters to 4 m, strips beyond
  const std::vector<Vector3f> roots = {{0, 0, -1}, {0, 0, -3}, {0, 0, -6}};
  std::vector<HairLevel> levels;
  choose_levels(r, LevelView{}, roots, levels);
  EXPECT_EQ(levels, (std::vector<HairLevel>{HairLevel::strands, HairLevel::clusters, HairLevel::strips}));
  // By width: an 8 mm cluster under 30 degrees on 480 px is 28.7 px at
  // 0.25 m, 7.2 px at 1 m and 1.2 px at 6 m: strands, clusters, strips.
  r.level = LevelChoice::by_width;
  levels.clear();
  choose_levels(r, LevelView{}, {{0, 0, -0.25f}, {0, 0, -1}, {0, 0, -6}}, levels);
  EXPECT_EQ(levels, (std::vector<HairLevel>{HairLevel::strands, HairLevel::clusters, HairLevel::strips}));
  r.level = LevelChoice::clusters;
  choose_levels(r, LevelView{}, roots, levels);
  EXPECT_EQ(levels, std::vector<HairLevel>(3, HairLevel::clusters));
}

TEST(ImageError, IsZeroForTheSamePictureAndCountsOnlyTheSubject) {
  RgbaImage a = blank(64, 64), b = blank(64, 64);
  EXPECT_EQ(image_error(a, b), 0.0);  // no subject at all
  // A 16 x 16 black square in both, and in b a second one beside it: half
  // the subject's blocks differ by full luminance.
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int k = 0; k < 3; ++k) {
        a.pixels[(size_t(y) * 64 + size_t(x)) * 4 + size_t(k)] = 0;
        b.pixels[(size_t(y) * 64 + size_t(x)) * 4 + size_t(k)] = 0;
        b.pixels[(size_t(y) * 64 + size_t(x + 32)) * 4 + size_t(k)] = 0;
      }
  EXPECT_EQ(image_error(a, a), 0.0);
  EXPECT_NEAR(image_error(a, b), 0.5, 1e-6);
  // A 1-pixel line moved within its 2x2 block is no error; a 2-pixel line
  // moved by one pixel across blocks is.
  RgbaImage e = blank(64, 64), f = blank(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int k = 0; k < 3; ++k) {
      e.pixels[(size_t(y) * 64 + 20) * 4 + size_t(k)] = 0;
      f.pixels[(size_t(y) * 64 + 21) * 4 + size_t(k)] = 0;
    }
  EXPECT_EQ(image_error(e, f), 0.0);
  RgbaImage c = blank(64, 64), d = blank(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int k = 0; k < 3; ++k) {
      for (int x : {20, 21}) c.pixels[(size_t(y) * 64 + size_t(x)) * 4 + size_t(k)] = 0;
      for (int x : {21, 22}) d.pixels[(size_t(y) * 64 + size_t(x)) * 4 + size_t(k)] = 0;
    }
  EXPECT_NEAR(image_error(c, d), 0.5, 1e-6);   // blocks 10 and 11: each half covered in one, full or empty in the other
  EXPECT_THROW(image_error(a, blank(32, 32)), Error);
}

TEST(BitmapText, DrawsLegibleGlyphsInsideTheImage) {
  RgbaImage img = blank(200, 40);
  const uint8_t ink[4] = {0, 0, 0, 255};
  EXPECT_EQ(text_width("FRAME 12", 2), (8 * 6 - 1) * 2);
  draw_text(img, 4, 4, "Frame 12.5 ms", 2, ink);
  size_t dark = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 4) dark += img.pixels[i] == 0;
  EXPECT_GT(dark, 200u);
  draw_text(img, 190, 35, "CLIPPED", 3, ink);  // mostly outside: no crash
  RgbaImage lower = blank(200, 40), upper = blank(200, 40);
  draw_text(lower, 4, 4, "level", 1, ink);
  draw_text(upper, 4, 4, "LEVEL", 1, ink);
  EXPECT_EQ(lower.pixels, upper.pixels);  // lower case is drawn as capitals
}

// The Kajiya-Kay highlight: strands whose direction is perpendicular to
// the half vector of the light (above the camera) and the eye catch it;
// without it they keep the paper's single shaded colour, dark brown.
TEST(Shading, KajiyaKayAddsAHighlightToStrands) {
  const Vector3f along = Vector3f(0, 1.77f, -0.57f).normalized();  // perpendicular to L + V at the centre
  std::vector<Vector3f> x;
  for (int s = 0; s < 200; ++s)
    for (int k = 0; k < 20; ++k) x.push_back(Vector3f(-0.05f + 0.0005f * float(s), 0.05f, 0.f) - 0.005f * float(k) * along);
  const std::vector<GlPrimitive> prims = {strand_lines_primitive(x, 20)};
  const OffscreenGl gl;
  OffscreenRenderer renderer;
  RenderRequest rr;
  rr.width = rr.height = 128;
  rr.camera = Camera{{0, 0, 0.3f}, {0, 0, 0}, {0, 1, 0}, 30, 0.01f, 10};
  auto centre_mean = [](const RgbaImage& img) {  // r + g + b over the middle 16 x 16, all hair
    double sum = 0;
    for (int y = 56; y < 72; ++y)
      for (int xx = 56; xx < 72; ++xx)
        for (int k = 0; k < 3; ++k) sum += img.pixels[(size_t(y) * 128 + size_t(xx)) * 4 + size_t(k)];
    return sum / 256;
  };
  const double plain = centre_mean(renderer.render(prims, rr));
  rr.kajiya_kay = true;
  const double highlighted = centre_mean(renderer.render(prims, rr));
  std::printf("mean r+g+b at the centre: %.0f plain, %.0f with Kajiya-Kay\n", plain, highlighted);
  EXPECT_LT(plain, 200);  // dark brown (white is 765)
  EXPECT_GT(highlighted, plain + 100);
}

// Rebuilding into the same primitives gives the same buffers as building
// fresh ones; what each costs a frame for 1000 clusters and 1000 strips of
// 40 masses (in turn, same process).
TEST(LodGeometry, InPlaceBuildEqualsFreshAndIsTimed) {
  std::vector<Vector3f> x;
  for (int s = 0; s < 1000; ++s) {
    const float a = 0.006f * float(s);
    const auto one = hanging(0.1f * std::cos(a), 0.1f * std::sin(a), 40);
    x.insert(x.end(), one.begin(), one.end());
  }
  const LodGeometry lod(40, 1, LodStyle{});
  for (HairLevel level : {HairLevel::clusters, HairLevel::strips}) {
    const std::vector<HairLevel> levels(1000, level);
    LodPrimitives in_place;
    lod.build_into(x, levels, Vector3f::Zero(), in_place);
    double fresh_ms = 0, in_place_ms = 0;
    using Clock = std::chrono::steady_clock;
    for (int round = 0; round < 2; ++round) {
      auto t0 = Clock::now();
      const std::vector<GlPrimitive> fresh = lod.build(x, levels, Vector3f::Zero());
      fresh_ms += std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / 2;
      t0 = Clock::now();
      lod.build_into(x, levels, Vector3f::Zero(), in_place);
      in_place_ms += std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / 2;
      ASSERT_EQ(fresh.size(), 1u);
      const GlPrimitive& p = level == HairLevel::clusters ? in_place.clusters : in_place.strips;
      EXPECT_EQ(fresh[0].vertices, p.vertices);
      EXPECT_EQ(fresh[0].indices, p.indices);
    }
    std::printf("1000 %s x 40 masses: %.1f ms fresh, %.1f ms rebuilt in place (%zu vertices)\n", hair_level_name(level),
                fresh_ms, in_place_ms, (level == HairLevel::clusters ? in_place.clusters : in_place.strips).vertex_count());
  }
}
