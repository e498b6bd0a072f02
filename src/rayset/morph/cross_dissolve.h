#pragma once

#include "rayset/core/image.h"

namespace rayset::morph {

// Throws InputError unless t ∈ [0, 1] (the in-between parameter of Eq. 4-19).
void CheckMorphT(double t);

// The cross-dissolve baseline: (1 − t) A + t B per pixel, no warping. Throws InputError when the
// images differ in size or t lies outside [0, 1].
ImageU8 CrossDissolve(const ImageU8& a, const ImageU8& b, double t);

}  // namespace rayset::morph
