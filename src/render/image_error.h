#pragma once
// How far a picture is from a reference picture of the same scene, as the
// LOD plan measures it: both are box-filtered 2 x 2 (a strand moved
// within its 2 x 2 block is not an error; across blocks it is), turned to
// luminance (Rec. 709), and the mean
// absolute difference (0 .. 1) is taken over the subject's pixels: those
// that are not the white background in either picture. So the figure is
// relative to the subject's size on screen: a far head is not "right"
// because it is small.
#include "io/write_png.h"

namespace hairlod {

// Throws Error when the sizes differ. 0 when neither has a subject pixel.
double image_error(const RgbaImage& candidate, const RgbaImage& reference);

}  // namespace hairlod
