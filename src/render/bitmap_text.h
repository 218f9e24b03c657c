#pragma once
// Labels on pictures without a font library: a 5 x 7 pixel font (digits,
// capital letters, lower case drawn as capitals, and . , : ; / % - + = ( ) _
// # * < > ! ?), drawn into an RGBA image at an integer scale. The viewer's
// overlay and the LOD charts' labelled renders use it.
#include <string_view>

#include "io/write_png.h"

namespace hairlod {

// Width in pixels of `text` at `scale` (6 px a character, 1 between them).
int text_width(std::string_view text, int scale = 1);

// Draws text with its top-left corner at (x, y); pixels outside are skipped.
// With a background, a box of it is filled behind the text first (1 scale
// pixel of margin).
void draw_text(RgbaImage& image, int x, int y, std::string_view text, int scale, const uint8_t colour[4],
               const uint8_t* background = nullptr);

}  // namespace hairlod
