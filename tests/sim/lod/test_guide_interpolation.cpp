// Render strands from guides: a render strand on a guide's root is that
// guide, the ties are the three nearest guides (against brute force), roots
// follow the head's pose, and 100 000 strands from 5 000 guides are
// interpolated and drawn, with the times printed.
#include "sim/lod/guide_interpolation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "gl/gl_buffers.h"
#include "render/offscreen_gl.h"
#include "render/render_scene.h"
#include "sim/lod/hair_geometry.h"

using namespace hairlod;
using Eigen::Vector3f;

namespace {

// Roots on the upper half of a 10 cm sphere (seeded), and guides hanging
// from them: down, swaying outwards with height.
std::vector<Vector3f> roots_on_cap(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  std::vector<Vector3f> out;
  while (int(out.size()) < n) {
    Vector3f p(g(rng), g(rng), g(rng));
    if (p.y() < 0.2f * p.norm()) continue;
    out.push_back(0.1f * p.normalized());
  }
  return out;
}
std::vector<Vector3f> hang(const std::vector<Vector3f>& roots, int masses) {
  std::vector<Vector3f> x;
  for (const Vector3f& r : roots)
    for (int k = 0; k < masses; ++k) {
      const float s = float(k) / float(masses - 1);
      x.push_back(r + 0.03f * s * Vector3f(r.x(), 0, r.z()).normalized() + Vector3f(0, -0.25f * s, 0));
    }
  return x;
}

// A 10 cm latitude-longitude sphere: the head to draw the hair on, and its
// upper part as the "scalp" the renderer frames.
TriMesh sphere(float min_y) {
  TriMesh m;
  const int rings = 24, segments = 48;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
      m.vertices.emplace_back(0.099 * std::sin(th) * std::cos(ph), 0.099 * std::cos(th), 0.099 * std::sin(th) * std::sin(ph));
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments, c = a + segments, d = b + segments;
      if (m.vertices[size_t(a)].y() < min_y) continue;
      m.faces.emplace_back(a, b, d);
      m.faces.emplace_back(a, d, c);
    }
  return m;
}

}  // namespace

TEST(GuideInterpolation, ARenderStrandOnAGuideRootIsThatGuide) {
  const int masses = 80;
  const std::vector<Vector3f> guide_roots = roots_on_cap(200, 1);
  const std::vector<Vector3f> guides = hang(guide_roots, masses);
  const GuideTies t = tie_to_guides(guide_roots, masses, {guide_roots[17], guide_roots[150]}, masses);
  std::vector<Vector3f> out;
  interpolate_strands(t, guides, Eigen::Isometry3f::Identity(), out);
  for (int k = 0; k < masses; ++k) {
    EXPECT_LT((out[size_t(k)] - guides[17 * size_t(masses) + size_t(k)]).norm(), 1e-6) << k;
    EXPECT_LT((out[size_t(masses + k)] - guides[150 * size_t(masses) + size_t(k)]).norm(), 1e-6) << k;
  }
}

TEST(GuideInterpolation, TiesAreTheThreeNearestGuidesAndRootsFollowTheHead) {
  const std::vector<Vector3f> guide_roots = roots_on_cap(500, 2), render_roots = roots_on_cap(2000, 3);
  std::vector<Vector3f> render = render_roots;
  render.push_back({0, 5, 0});  // 5 m away, far outside the guides' box
  const GuideTies t = tie_to_guides(guide_roots, 80, render, 20);
  ASSERT_EQ(t.strands(), render.size());
  for (size_t r = 0; r < render.size(); ++r) {
    std::vector<std::pair<float, int>> all;
    for (int g = 0; g < int(guide_roots.size()); ++g) all.push_back({(guide_roots[size_t(g)] - render[r]).squaredNorm(), g});
    std::partial_sort(all.begin(), all.begin() + 3, all.end());
    for (int k = 0; k < 3; ++k) ASSERT_EQ(t.guide[r][size_t(k)], all[size_t(k)].second) << "render strand " << r;
    ASSERT_NEAR(t.weight[r][0] + t.weight[r][1] + t.weight[r][2], 1, 1e-5);
    ASSERT_GE(t.weight[r][0], t.weight[r][2]);
  }
  // Moved head: the guides move rigidly with it, so do the interpolated strands.
  const Eigen::Isometry3f pose = Eigen::Translation3f(0.1f, -0.05f, 0.2f) * Eigen::AngleAxisf(0.7f, Vector3f(1, 2, 3).normalized());
  std::vector<Vector3f> guides = hang(guide_roots, 80), still, moved;
  interpolate_strands(t, guides, Eigen::Isometry3f::Identity(), still);
  for (auto& g : guides) g = pose * g;
  interpolate_strands(t, guides, pose, moved, 2);
  for (size_t i = 0; i < still.size(); ++i) ASSERT_LT((pose * still[i] - moved[i]).norm(), 2e-6) << i;
}

TEST(GuideInterpolation, HundredThousandStrandsFromFiveThousandGuidesAreDrawn) {
  const int guide_masses = 80, points = 20;
  const std::vector<Vector3f> guide_roots = roots_on_cap(5000, 4), render_roots = roots_on_cap(100000, 5);
  auto t0 = std::chrono::steady_clock::now();
  const GuideTies t = tie_to_guides(guide_roots, guide_masses, render_roots, points);
  const double tie_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<Vector3f> guides = hang(guide_roots, guide_masses);
  std::vector<Vector3f> x;
  interpolate_strands(t, guides, Eigen::Isometry3f::Identity(), x);  // first touch of the 24 MB out of the timing
  double ms[2] = {0, 0};
  for (int threads : {1, 2}) {
    t0 = std::chrono::steady_clock::now();
    for (int rep = 0; rep < 5; ++rep) interpolate_strands(t, guides, Eigen::Isometry3f::Identity(), x, threads);
    ms[threads - 1] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / 5;
  }
  ASSERT_EQ(x.size(), 100000u * points);
  t0 = std::chrono::steady_clock::now();
  const GlPrimitive lines = strand_lines_primitive(x, points);
  const double lines_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const OffscreenGl gl;
  RenderRequest rr;
  rr.view = View::side, rr.width = rr.height = 480;
  t0 = std::chrono::steady_clock::now();
  const RgbaImage img = render_scene({triangle_mesh_primitive("head", sphere(-1)), triangle_mesh_primitive("scalp", sphere(0.02f)), lines}, rr);
  const double render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  size_t hair = 0;  // brown: red well above blue (the head is grey, the background white)
  for (size_t i = 0; i < img.pixels.size(); i += 4) hair += img.pixels[i] > img.pixels[i + 2] + 20;
  std::printf("100000 strands x %d points from 5000 guides: tie %.0f ms once; per frame interpolate %.1f ms (1 thread), "
              "%.1f ms (2), line buffers %.0f ms, draw %.0f ms (llvmpipe, 480 x 480); hair on %.1f %% of the image\n",
              points, tie_ms, ms[0], ms[1], lines_ms, render_ms, 100.0 * double(hair) / double(img.pixels.size() / 4));
  EXPECT_GT(hair, img.pixels.size() / 4 / 20) << "the strands must show";
}

// Straight into a vertex buffer: the same floats as interpolating and then
// writing the lines, for render strands of fewer, as many and more points
// than the guides have masses, on 1 and 2 threads; written in place (the
// buffer's pointer and the floats past its end untouched), frame after
// frame; the indices made once by write_strand_lines stay.
TEST(GuideInterpolation, LinesStraightIntoTheBufferAreTheLinesOfTheStrands) {
  const std::vector<Vector3f> guide_roots = roots_on_cap(300, 6), render_roots = roots_on_cap(3000, 7);
  const int guide_masses = 24;
  const std::vector<Vector3f> guides = hang(guide_roots, guide_masses);
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.rotate(Eigen::AngleAxisf(0.4f, Vector3f(1, 2, 3).normalized())).pretranslate(Vector3f(0.01f, -0.02f, 0.3f));
  for (const int points : {7, 24, 50}) {
    const GuideTies t = tie_to_guides(guide_roots, guide_masses, render_roots, points);
    std::vector<Vector3f> x;
    interpolate_strands(t, guides, pose, x);
    GlPrimitive expected;
    write_strand_lines(x, points, expected);
    const std::vector<uint32_t> indices = expected.indices;
    write_strand_lines(x, points, expected);  // again: the same indices, not rebuilt wrong
    ASSERT_EQ(expected.indices, indices);
    ASSERT_EQ(indices.size(), 2 * (x.size() - t.strands()));
    const size_t floats = t.strands() * size_t(points) * 6;
    std::vector<float> buffer(floats + 64, -7.f);  // 64 guard floats past the end
    const float* const place = buffer.data();
    for (const int threads : {1, 2}) {
      std::fill(buffer.begin(), buffer.begin() + std::ptrdiff_t(floats), 0.f);
      interpolate_strand_lines(t, guides, pose, buffer.data(), threads);
      ASSERT_EQ(buffer.data(), place);
      for (size_t i = 0; i < floats; ++i) ASSERT_EQ(buffer[i], expected.vertices[i]) << points << " points, float " << i;
      for (size_t i = floats; i < buffer.size(); ++i) ASSERT_EQ(buffer[i], -7.f) << "written past the end";
    }
  }
}

// The four-at-a-time paths (SSE2) give the plain formulas' floats, bit for
// bit, on strands whose point counts leave every remainder and whose
// segments include coincident points: the points, x_r[k] = pose * root +
// sum_i w_i (g_i[k] - g_i[0]) (render points as many as guide masses, so k'
// = k), and the lines' tangents, d / sqrt(|d|^2) (+Y where d = 0), as the
// one-at-a-time code before them computed them.
TEST(GuideInterpolation, FourAtATimeGivesThePlainFormulasFloats) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> jitter(-0.004f, 0.004f);
  const std::vector<Vector3f> guide_roots = roots_on_cap(60, 8), render_roots = roots_on_cap(400, 9);
  const Eigen::Isometry3f pose = Eigen::Translation3f(0.02f, 0.01f, -0.3f) * Eigen::AngleAxisf(0.5f, Vector3f(3, 1, 2).normalized());
  for (const int n : {2, 5, 7, 8, 24, 33}) {
    std::vector<Vector3f> guides = hang(guide_roots, n);
    for (auto& g : guides) g = pose * (g + Vector3f(jitter(rng), jitter(rng), jitter(rng)));
    const GuideTies t = tie_to_guides(guide_roots, n, render_roots, n);
    std::vector<Vector3f> x;
    interpolate_strands(t, guides, pose, x);
    for (size_t r = 0; r < t.strands(); ++r) {
      const Vector3f root = pose * t.root[r];
      const Vector3f* g[3];
      for (int i = 0; i < 3; ++i) g[i] = &guides[size_t(t.guide[r][size_t(i)]) * size_t(n)];
      for (int k = 0; k < n; ++k) {
        const Vector3f expected = root + t.weight[r][0] * (g[0][k] - g[0][0]) + t.weight[r][1] * (g[1][k] - g[1][0]) +
                                  t.weight[r][2] * (g[2][k] - g[2][0]);
        ASSERT_EQ(x[r * size_t(n) + size_t(k)], expected) << n << " points, strand " << r << ", point " << k;
      }
    }
  }
  for (int n = 1; n <= 13; ++n) {
    std::vector<Vector3f> x;
    for (int k = 0; k < n; ++k) x.push_back(k % 3 == 2 ? x.back() : Vector3f(jitter(rng), jitter(rng), jitter(rng)));
    std::vector<float> v(6 * size_t(n));
    write_strand_line_vertices(x.data(), n, v.data());
    for (int i = 0; i < n; ++i) {
      const Vector3f d = n == 1 ? Vector3f::Zero() : i + 1 < n ? Vector3f(x[size_t(i) + 1] - x[size_t(i)]) : Vector3f(x[size_t(i)] - x[size_t(i) - 1]);
      const float d2 = d.squaredNorm();
      const Vector3f tangent = d2 > 0 ? Vector3f(d / std::sqrt(d2)) : Vector3f::UnitY();
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(v[6 * size_t(i) + size_t(c)], x[size_t(i)][c]) << n << " points, point " << i;
        ASSERT_EQ(v[6 * size_t(i) + 3 + size_t(c)], tangent[c]) << n << " points, point " << i << " tangent";
      }
    }
  }
}
