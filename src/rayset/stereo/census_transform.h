#pragma once

#include <cstdint>

#include "rayset/core/image.h"

namespace rayset::stereo {

// Census transform (Zabih and Woodfill 1994) of the intensity (sum of channels): bit i of a
// pixel's code says whether the i-th neighbour of its (2 · radius_x + 1) × (2 · radius_y + 1)
// window, the centre left out, is darker than the centre. The Hamming distance of two codes is
// a matching cost that depends only on the order of intensities, so it ignores gain and offset
// differences between the cameras. Borders replicate. At most 64 neighbours. Writes rows
// [y_begin, y_end) into `codes`, width codes per row one after another: a consumer that works
// through the rows in chunks holds only a chunk's codes.
void CensusTransformRows(const ImageU8& image, int radius_x, int radius_y, int y_begin, int y_end,
                         std::uint64_t* codes);

// Neighbours in the window, i.e. bits of a code.
inline int CensusBits(int radius_x, int radius_y) {
  return (2 * radius_x + 1) * (2 * radius_y + 1) - 1;
}

// The bits of column x's codes whose neighbours lie inside [0, width) horizontally. Near the
// left and right borders the replicated neighbours of two matched pixels are different pixels
// of the scene, so a matching cost should compare only the bits both have inside.
std::uint64_t CensusInsideBits(int x, int width, int radius_x, int radius_y);

}  // namespace rayset::stereo
