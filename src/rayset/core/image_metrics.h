#pragma once

#include "rayset/core/image.h"

namespace rayset {

// The image comparisons every evaluation reports, against ground truth of the same size and
// channel count (8-bit values, peak 255). Each throws InputError for mismatched images or mask.

// Peak signal-to-noise ratio over every channel of the pixels where `mask` (one channel,
// optional) is non-zero: 10 log10(255² / MSE); +inf where they agree, NaN when the mask selects
// no pixel.
double ImagePsnrDb(const ImageU8& a, const ImageU8& b, const ImageU8* mask = nullptr);

// Structural similarity (Wang, Bovik, Sheikh and Simoncelli 2004) with an 11 × 11 Gaussian
// window of σ = 1.5, K1 = 0.01, K2 = 0.03, L = 255, the image mirrored at its borders (OpenCV's
// BORDER_REFLECT), averaged over pixels and channels.
double ImageSsim(const ImageU8& a, const ImageU8& b);

}  // namespace rayset
