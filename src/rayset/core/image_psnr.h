#pragma once

#include "rayset/core/image.h"

namespace rayset {

// Peak signal-to-noise ratio of two 8-bit images of one size and channel count, over every
// channel of the pixels where `mask` (one channel, optional) is non-zero, peak 255:
// 10 log10(255² / MSE); +inf where they agree, NaN when the mask selects no pixel. Throws
// InputError for mismatched images or mask.
double ImagePsnrDb(const ImageU8& a, const ImageU8& b, const ImageU8* mask = nullptr);

}  // namespace rayset
