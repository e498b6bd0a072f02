#pragma once

#include "rayset/core/image.h"

namespace rayset::morph {

// |a − b| per channel times `gain`, clamped to 255 (black: no difference).
ImageU8 AbsoluteDifference(const ImageU8& a, const ImageU8& b, double gain = 4);

}  // namespace rayset::morph
