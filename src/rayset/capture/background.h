#pragma once

#include "rayset/capture/picture_sequence.h"
#include "rayset/core/image.h"

namespace rayset::capture {

// The static part of a camera's view: the per-pixel median of `samples` pictures spread evenly
// over its first `count` pictures. Objects that move leave it (they cover a pixel in fewer
// than half the samples), so features and lines found in it belong to the scene's fixed
// part. Memory: `samples` pictures, whatever the video's length.
ImageU8 MedianPicture(PictureSequence& pictures, int count, int samples = 15);

}  // namespace rayset::capture
