#pragma once

#include "rayset/core/image.h"
#include "rayset/stereo/cost_volume.h"

namespace rayset::stereo {

// Disparity indices into a range that starts at some minimum disparity, kNoDisparity where a
// pixel has none.
using DisparityIndexImage = Image<DisparityIndex>;

// The disparities in pixels, min_disparity + index, and +inf where there is none: the maps the
// command line writes. Rows in parallel.
ImageF ToDisparityPx(const DisparityIndexImage& index, int min_disparity);
// The same for one row of `width` pixels.
void ToDisparityPx(const DisparityIndex* index, int width, int min_disparity, float* px);

}  // namespace rayset::stereo
