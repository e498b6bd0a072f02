#pragma once

#include <string>

#include "rayset/core/image.h"

namespace rayset {

// PFM in the Middlebury convention: "Pf" (1 channel) or "PF" (3 channels), then width and
// height, then the scale (negative: little-endian), then float rows stored bottom to top.
// Images here are top to bottom; the flip happens in these two functions only.
// Throws InputError naming the file for a missing, truncated or malformed file.
ImageF ReadPfm(const std::string& path);
// Writes little-endian; `image` must have 1 or 3 channels.
void WritePfm(const std::string& path, const ImageF& image);

}  // namespace rayset
