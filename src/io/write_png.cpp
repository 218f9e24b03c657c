#include "io/write_png.h"

#include <stb_image_write.h>

#include <string>

#include "core/error.h"
#include "io/atomic_write.h"

namespace hairlod {
namespace {
void append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}
}  // namespace

std::string png_bytes(const RgbaImage& image) {
  std::string bytes;
  if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.pixels.data(), image.width * 4))
    throw Error("cannot encode a " + std::to_string(image.width) + "x" + std::to_string(image.height) + " PNG");
  return bytes;
}

void write_png(const std::filesystem::path& path, const RgbaImage& image) {
  write_file_atomically(path, png_bytes(image));
}

}  // namespace hairlod
