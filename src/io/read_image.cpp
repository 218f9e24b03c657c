#include "io/read_image.h"

#include <stb_image.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"

namespace hairlod {
namespace {

constexpr long long kMaxPixels = 8192LL * 8192;  // an 8K mask; stb_image itself stops at 16384 a side

// stb_image allocates a PNG's IDAT buffer by the length a chunk claims
// before reading it, so 40 bytes claiming 1.6 GB allocate 1.6 GB (found by
// fuzz_mask). Every chunk must fit in the bytes that follow it.
// And a first IDAT chunk of 0 bytes makes it memcpy to a null buffer
// (undefined; found by fuzz_mask), so that is refused too.
void check_png_chunks(const std::string& bytes, const std::filesystem::path& path) {
  size_t at = 8;  // past the signature
  bool idat = false;
  while (at + 8 <= bytes.size()) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
    const std::uint64_t length = (std::uint64_t(p[0]) << 24) | (p[1] << 16) | (p[2] << 8) | p[3];
    const std::string type(bytes.data() + at + 4, 4);
    if (length + 12 > bytes.size() - at)
      fail(path, "PNG chunk '" + type + "' claims " + std::to_string(length) + " bytes, more than the file holds (cut short or corrupt)");
    if (type == "IDAT" && !idat && length == 0) fail(path, "a PNG whose first image data chunk (IDAT) is empty");
    idat = idat || type == "IDAT";
    at += 12 + length;
    if (type == "IEND") return;
  }
}

// stb_image 2.27 reads a PNM header's numbers into an int without a bound
// (signed overflow, undefined), reads a 16-bit PNM past its buffer, and fills
// a raster cut short (all three found by fuzz_mask). So here first: width,
// height and the largest value each a number up to 65535, 8 bits a channel
// (largest value <= 255), and the whole raster in the file.
void check_pnm(const std::string& bytes, const std::filesystem::path& path) {
  size_t at = 2;
  long numbers[3] = {};
  for (long& value : numbers) {
    while (at < bytes.size() && (std::isspace(static_cast<unsigned char>(bytes[at])) || bytes[at] == '#')) {
      if (bytes[at] == '#')
        while (at < bytes.size() && bytes[at] != '\n' && bytes[at] != '\r') ++at;
      else
        ++at;
    }
    size_t digits = 0;
    while (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at])) && digits < 6) value = value * 10 + (bytes[at++] - '0'), ++digits;
    if (digits == 0 || value > 65535 || (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at]))))
      fail(path, "a PNM header whose width, height or largest value is not a number from 0 to 65535");
  }
  if (numbers[2] > 255) fail(path, "a 16-bit PNM (largest value " + std::to_string(numbers[2]) + "); save the mask with 8 bits a channel");
  const long long raster = static_cast<long long>(numbers[0]) * numbers[1] * (bytes[1] == '6' ? 3 : 1);
  if (static_cast<long long>(bytes.size()) - static_cast<long long>(at) - 1 < raster)
    fail(path, "a PNM of " + std::to_string(numbers[0]) + "x" + std::to_string(numbers[1]) + " pixels cut short (" +
                   std::to_string(raster) + " raster bytes needed)");
}

}  // namespace

float GrayImage::sample(float u, float v) const {
  const int x = std::clamp(static_cast<int>(u * width), 0, width - 1);
  const int y = std::clamp(static_cast<int>((1.f - v) * height), 0, height - 1);
  return pixels[static_cast<size_t>(y) * width + x];
}

GrayImage read_gray_image(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) fail(path, "no such file");
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* data_in = reinterpret_cast<const stbi_uc*>(bytes.data());
  if (bytes.size() >= 3 && data_in[0] == 0xFF && data_in[1] == 0xD8 && data_in[2] == 0xFF)
    fail(path, "JPEG images are not read (a mask needs clean edges, and the JPEG decoder is left out: "
               "io/stb_image.cpp); save the mask as PNG");
  if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) check_png_chunks(bytes, path);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '6')) check_pnm(bytes, path);
  const int size = bytes.size() > size_t(INT32_MAX) ? INT32_MAX : int(bytes.size());
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(data_in, size, &w, &h, &channels))
    fail(path, std::string("not a readable image (PNG, BMP, TGA, PGM/PPM): ") + stbi_failure_reason());
  if (w < 1 || h < 1 || static_cast<long long>(w) * h > kMaxPixels)  // stb reads a PNM of 0 rows (found by fuzz_mask)
    fail(path, "an image of " + std::to_string(w) + "x" + std::to_string(h) + " pixels; a mask has 1 to 8192x8192");
  // No format here packs more than about 1032 pixels into a byte (deflate's
  // limit; TGA's run-length 64), and stb_image fills what a cut file lacks:
  // a 21-byte TGA claiming 8448x6144 decoded to 52 million pixels of nothing,
  // 10 s under ASan (found by fuzz_mask).
  if (static_cast<long long>(w) * h > 1100LL * static_cast<long long>(bytes.size()))
    fail(path, std::to_string(bytes.size()) + " bytes cannot hold an image of " + std::to_string(w) + "x" + std::to_string(h) +
                   " pixels (cut short or corrupt)");
  unsigned char* data = stbi_load_from_memory(data_in, size, &w, &h, &channels, 1);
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
