#include "gl/hair_textures.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace hairlod {

HairTextures make_hair_textures(const HairTextureParams& p) {
  std::mt19937 rng(p.seed);
  std::uniform_real_distribution<float> jitter(-0.25f, 0.25f), shade(0.75f, 1.25f), width(0.6f, 1.0f);
  // Strand s: centre c_s, half-width w_s (in strand spacings), brightness b_s.
  struct Strand { float centre, half_width, brightness, wave; };
  std::vector<Strand> strands;
  for (int s = 0; s < p.strands; ++s)
    strands.push_back({(s + 0.5f + jitter(rng)) / p.strands, 0.5f * width(rng) / p.strands, shade(rng), jitter(rng)});
  HairTextures t;
  for (RgbaImage* img : {&t.base_colour, &t.normal}) {
    img->width = p.width, img->height = p.height;
    img->pixels.assign(static_cast<size_t>(p.width) * p.height * 4, 0);
  }
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const float u = (x + 0.5f) / p.width, v = (y + 0.5f) / p.height;
      // The nearest strand, wavering slowly along v.
      float best = 1e9f, slope = 0, brightness = 0, coverage = 0;
      for (const Strand& s : strands) {
        const float c = s.centre + 0.15f * s.half_width * std::sin(6.2832f * (2 * v + s.wave));
        const float d = (u - c) / s.half_width;  // -1..1 across the strand
        if (std::abs(d) < std::abs(best)) {
          best = d;
          const float h = std::sqrt(std::max(0.f, 1 - d * d));
          coverage = h > 0 ? 1.f : 0.f;
          slope = h > 1e-3f ? -d / h : 0.f;  // dh/dx in strand half-widths
          brightness = s.brightness * (0.55f + 0.45f * h);
        }
      }
      uint8_t* c = &t.base_colour.pixels[(static_cast<size_t>(y) * p.width + x) * 4];
      for (int k = 0; k < 3; ++k) c[k] = static_cast<uint8_t>(std::clamp(p.colour[k] * brightness, 0.f, 1.f) * 255);
      c[3] = static_cast<uint8_t>(255 * (0.25f + 0.75f * coverage));
      // Normal of the height field at half its slope, tilted at most 56 degrees
      // (|n_x| <= 1.5 before normalising): the strand edges stay readable.
      float nx = -0.5f * std::clamp(slope, -3.f, 3.f), ny = 0, nz = 1;
      const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      nx /= len, ny /= len, nz /= len;
      uint8_t* n = &t.normal.pixels[(static_cast<size_t>(y) * p.width + x) * 4];
      n[0] = static_cast<uint8_t>(std::lround((0.5f * nx + 0.5f) * 255));
      n[1] = static_cast<uint8_t>(std::lround((0.5f * ny + 0.5f) * 255));
      n[2] = static_cast<uint8_t>(std::lround((0.5f * nz + 0.5f) * 255));
      n[3] = 255;
    }
  return t;
}

}  // namespace hairlod
