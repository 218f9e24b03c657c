#pragma once
// tinygltf as every file of ours includes it: compiled here (gl/tiny_gltf.cpp),
// not taken from Debian's libtinygltf.so, so the sanitizer and fuzz builds
// instrument the glTF parser with the rest of our code. Images are neither
// decoded nor encoded (our files carry textures as PNG bytes we make and
// never read back); a glb's images are skipped by no_image_loader.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

namespace hairlod {

// For TinyGLTF::SetImageLoader: keeps an image undecoded.
inline bool no_image_loader(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

}  // namespace hairlod
