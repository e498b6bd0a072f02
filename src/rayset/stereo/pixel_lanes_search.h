#pragma once

#include <cstddef>
#include <cstdint>
#include <experimental/simd>

#include "rayset/stereo/cost_volume.h"

namespace rayset::stereo {

// The λ = 0 search of pixels whose costs are their 16-bit codes (the first iteration of a
// scanline's relaxation, before either view has a match) with pixels in the lanes rather than
// disparities: a pixel's cells then arrive in the order of k, each vector of them serves a
// vector of pixels, and no horizontal reduction is needed per pixel. The right view reads the
// same transposed codes along diagonals, so that it needs no skewed copy.

using PixelLanes = std::experimental::native_simd<std::uint16_t>;

// A scanline's codes (width × D in the layout of CostVolume::row) transposed: cell k of pixel x
// at out[k · pitch + x], pitch ≥ width.
void TransposeCodes(const std::uint16_t* codes, int width, int num_d, std::size_t pitch,
                    std::uint16_t* out);

// The suggestion of pixels [begin, end) (a whole number of PixelLanes) at λ = 0, exactly as
// FindBestTwoMatchesInOnePass (best_two_matches.h) gives it for the decoded costs: the first
// index of the smallest code, the margin (cost of the smallest code more than `tolerance` from
// it, less the smallest cost) and that runner-up cost, +inf where there is none. Cell k of pixel
// p is transposed[k · pitch + p + offset + slope · k]: the left view's (offset = slope = 0) or
// the right view's (offset = d_min, slope = 1, every cell inside the row).
void FindBestTwoCodesByPixel(const std::uint16_t* transposed, std::size_t pitch, int offset,
                             int slope, int begin, int end, int num_d, int tolerance,
                             float cost_per_code, DisparityIndex* best, float* margin,
                             float* runner_up);

}  // namespace rayset::stereo
