#pragma once

#include "rayset/core/image.h"

namespace rayset::capture {

// Section 6.5.2: de-interlacing by field selection. The two fields of a frame were exposed at
// different times, so each is kept apart and the other's lines are dropped. A field of a W × H
// frame holds H/2 lines; it is resampled to (W/2) × (H/2) so that its pixels keep the frame's
// aspect, and both fields land on one pixel lattice: picture pixel (i, j) covers the frame's
// [2i, 2i + 2) × [2j, 2j + 2) (the upper field's lines are shifted down, the lower field's up,
// by a quarter of a picture line), so intrinsics calibrated on full frames hold for either
// field after ScaleIntrinsics(k, 0.5). `upper` picks the field with the frame's top line.
// Throws InputError for an odd or too small frame size.
ImageU8 ExtractField(const ImageU8& frame, bool upper);

}  // namespace rayset::capture
