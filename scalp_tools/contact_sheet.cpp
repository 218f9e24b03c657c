#include "scalp_tools/contact_sheet.h"

#include <algorithm>

#include "gl/package_format.h"
#include "gl/read_glb.h"
#include "io/write_png.h"
#include "render/bitmap_text.h"
#include "render/offscreen_gl.h"
#include "render/render_scene.h"

namespace hairlod {
namespace {

void blit(RgbaImage& dst, const RgbaImage& src, int x0, int y0) {
  for (int y = 0; y < src.height && y0 + y < dst.height; ++y)
    std::copy_n(&src.pixels[4 * y * src.width], 4 * std::min(src.width, dst.width - x0),
                &dst.pixels[4 * ((y0 + y) * dst.width + x0)]);
}

void fill(RgbaImage& img, int x0, int y0, int w, int h, const uint8_t c[4]) {
  for (int y = y0; y < std::min(img.height, y0 + h); ++y)
    for (int x = x0; x < std::min(img.width, x0 + w); ++x) std::copy_n(c, 4, &img.pixels[4 * (y * img.width + x)]);
}

// Cuts text to what fits in `width` pixels at scale 1.
std::string fit(const std::string& text, int width) {
  std::string t = text;
  while (!t.empty() && text_width(t) > width) t.pop_back();
  return t.size() < text.size() && t.size() > 3 ? t.substr(0, t.size() - 3) + "..." : t;
}

}  // namespace

void write_contact_sheet(const std::vector<SheetEntry>& entries, const std::filesystem::path& png,
                         const SheetParams& p) {
  const int label = 24, head_w = 2 * p.cell, cols = std::max(1, std::min<int>(p.columns, entries.size()));
  const int rows = (static_cast<int>(entries.size()) + cols - 1) / cols;
  RgbaImage sheet;
  sheet.width = cols * head_w;
  sheet.height = std::max(1, rows) * (p.cell + label);
  sheet.pixels.assign(4 * sheet.width * sheet.height, 255);
  const uint8_t black[4] = {0, 0, 0, 255}, grey[4] = {200, 200, 200, 255}, red[4] = {160, 0, 0, 255};
  const OffscreenGl gl;
  OffscreenRenderer renderer;
  for (size_t i = 0; i < entries.size(); ++i) {
    const SheetEntry& e = entries[i];
    const int x0 = static_cast<int>(i % cols) * head_w, y0 = static_cast<int>(i / cols) * (p.cell + label);
    if (e.package.empty()) {
      fill(sheet, x0 + 2, y0 + 2, head_w - 4, p.cell - 4, grey);
      draw_text(sheet, x0 + 8, y0 + p.cell / 2, "FAILED", 2, red);
    } else {
      const std::vector<GlPrimitive> prims = read_glb(e.package / package_format::kGlbFile);
      int k = 0;
      for (const char* view : {"front", "side"}) {
        RenderRequest r;
        r.width = r.height = p.cell;
        parse_view(view, r.view);
        blit(sheet, renderer.render(prims, r), x0 + k++ * p.cell, y0);
      }
    }
    draw_text(sheet, x0 + 4, y0 + p.cell + 2, fit(e.name, head_w - 8), 1, black);
    draw_text(sheet, x0 + 4, y0 + p.cell + 12, fit(e.caption, head_w - 8), 1, e.package.empty() ? red : black);
  }
  write_png(png, sheet);
}

}  // namespace hairlod
