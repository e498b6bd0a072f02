#pragma once

#include <cstdint>

namespace rayset {

// The 8-bit sRGB code (IEC 61966-2-1) of a linear value: the code c whose interval of linear
// values, between the linear values of c − ½ and c + ½, holds `linear` (0 below 0, 255 above 1
// and for NaN), so the encoding rounds the exact curve to the nearest code. The one encoder of
// the project: images (core/io/image_io.h) and rayset samples use it.
std::uint8_t LinearToSrgb8(float linear);

}  // namespace rayset
