#pragma once
// PNG output (stb_image_write), written atomically.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hairlod {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major from the top row, 4 bytes a pixel
};

void write_png(const std::filesystem::path& path, const RgbaImage& image);
std::string png_bytes(const RgbaImage& image);

}  // namespace hairlod
