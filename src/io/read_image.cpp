#include "io/read_image.h"

#include <stb_image.h>

#include <algorithm>

#include "core/error.h"

namespace hairlod {

float GrayImage::sample(float u, float v) const {
  const int x = std::clamp(static_cast<int>(u * width), 0, width - 1);
  const int y = std::clamp(static_cast<int>((1.f - v) * height), 0, height - 1);
  return pixels[static_cast<size_t>(y) * width + x];
}

GrayImage read_gray_image(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) fail(path, "no such file");
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &w, &h, &channels, 1);
  if (!data) fail(path, std::string("not a readable image: ") + stbi_failure_reason());
  GrayImage img;
  img.width = w;
  img.height = h;
  img.pixels.resize(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = data[i] / 255.f;
  stbi_image_free(data);
  return img;
}

}  // namespace hairlod
