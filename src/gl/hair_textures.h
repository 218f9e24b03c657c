#pragma once
// Textures for clusters and strips, made by our own code: a strand texture
// that reads as about 30 strands across its width (colour, and alpha fading
// between strands) and the tangent-space normal map of the same strands
// (each strand a half-cylinder height field h(u) = sqrt(1 - x^2), normal
// (-dh/du, 0, 1) normalised, encoded as 0.5 n + 0.5). Seeded, deterministic.
#include "io/write_png.h"

namespace hairlod {

struct HairTextureParams {
  int width = 256, height = 512;
  int strands = 30;
  float colour[3] = {0.30f, 0.17f, 0.08f};  // dark brown
  unsigned seed = 7;
};

struct HairTextures {
  RgbaImage base_colour;  // u across the strands, v along them
  RgbaImage normal;
};

HairTextures make_hair_textures(const HairTextureParams& params = {});

}  // namespace hairlod
