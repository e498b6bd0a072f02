#pragma once

#include "rayset/core/image.h"

namespace rayset {

// Peak signal-to-noise ratio in dB of two 8-bit images over all channels, over the pixels where
// `mask` (1 channel, optional) is non-zero; +inf when they agree.
double MaskedPsnrDb(const ImageU8& a, const ImageU8& b, const ImageU8* mask = nullptr);

// |a − b| per channel times `gain`, clamped to 255 (black: no difference).
ImageU8 AbsoluteDifference(const ImageU8& a, const ImageU8& b, double gain = 4);

}  // namespace rayset
