#pragma once

#include "rayset/core/image.h"

namespace rayset::render {

// Structural similarity (Wang, Bovik, Sheikh and Simoncelli 2004) with an 11 × 11 Gaussian
// window of σ = 1.5, K1 = 0.01, K2 = 0.03, L = 255, averaged over pixels and channels.
double ImageSsim(const ImageU8& a, const ImageU8& b);

}  // namespace rayset::render
