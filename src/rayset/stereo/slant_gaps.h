#pragma once

#include <cstdint>

#include "rayset/core/image.h"
#include "rayset/stereo/disparity_index_image.h"

namespace rayset::stereo {

// One-pixel gaps that a one-to-one matching at integer disparities leaves on slanted surfaces
// (an extension of §5.3.1). Where the disparity grows by one from left pixel x − 1 to x + 1, the
// two neighbours match adjacent right pixels, so x has no right pixel left: the relaxation's
// weak consistency update treats it as occluded (its match at the smaller disparity lies in the
// occlusion zone of x + 1, the larger one in the inhibition zone of x − 1). Such a pixel sees
// the surface between its neighbours, whose disparities it lies within one of; it gets the
// smaller one. On Aloe at half size these gaps run down the slanted background every few
// pixels and are 1.5 % of the pixels (docs/stereo.md).
//
// In the left view a gap is x with left[x − 1] = k, left[x + 1] = k + 1 and no value at x; in the
// right view (index k at right pixel q: left pixel q + d_min + k) it is q with right[q − 1] = k,
// right[q + 1] = k − 1. The reliability of a closed pixel is the smaller of its neighbours'.
// Returns the number of pixels closed in both views.
std::int64_t CloseSlantGaps(DisparityIndexImage& left, ImageF& left_reliability,
                            DisparityIndexImage& right, ImageF& right_reliability);

}  // namespace rayset::stereo
