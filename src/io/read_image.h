#pragma once
// Read an image (PNG, BMP, TGA, PGM/PPM through stb_image, io/stb_image.cpp; not
// JPEG) as grey levels, at most 8192 x 8192 pixels.
#include <filesystem>
#include <vector>

namespace hairlod {

struct GrayImage {
  int width = 0, height = 0;
  std::vector<float> pixels;  // row-major from the top row, 0 = black, 1 = white
  // Nearest pixel at texture coordinate (u, v), (0, 0) being the image's
  // bottom-left corner (the OpenGL and OBJ convention); u, v clamped to [0, 1].
  float sample(float u, float v) const;
};

// Throws Error naming the file when it is not an image stb can read.
GrayImage read_gray_image(const std::filesystem::path& path);

}  // namespace hairlod
