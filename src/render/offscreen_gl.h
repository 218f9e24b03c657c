#pragma once
// An OpenGL 3.3 core context with no window: EGL's surfaceless platform
// (Mesa llvmpipe on a machine without a GPU, the GPU's driver where there is
// one). Rendering goes into framebuffer objects.
#include <string>

namespace hairlod {

class OffscreenGl {
 public:
  // Throws Error saying which Debian packages to install when EGL or GL 3.3 cannot start.
  OffscreenGl();
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace hairlod
