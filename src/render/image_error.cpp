#include "render/image_error.h"

#include <cmath>
#include <vector>

#include "core/error.h"

namespace hairlod {
namespace {

// Luminance of 2 x 2 blocks, 0 .. 1.
std::vector<float> block_luminance(const RgbaImage& img, int& w, int& h) {
  w = img.width / 2, h = img.height / 2;
  std::vector<float> out(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float sum = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const uint8_t* p = &img.pixels[(size_t(2 * y + dy) * size_t(img.width) + size_t(2 * x + dx)) * 4];
          sum += 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
        }
      out[size_t(y) * size_t(w) + size_t(x)] = sum / (4 * 255.f);
    }
  return out;
}

}  // namespace

double image_error(const RgbaImage& a, const RgbaImage& ref) {
  if (a.width != ref.width || a.height != ref.height) throw Error("image_error: the pictures' sizes differ");
  int w, h;
  const std::vector<float> la = block_luminance(a, w, h), lr = block_luminance(ref, w, h);
  const float background = 0.99f;  // the renderer clears to white
  double sum = 0;
  size_t subject = 0;
  for (size_t i = 0; i < la.size(); ++i) {
    if (la[i] >= background && lr[i] >= background) continue;
    sum += std::abs(double(la[i]) - double(lr[i]));
    ++subject;
  }
  return subject ? sum / double(subject) : 0.0;
}

}  // namespace hairlod
