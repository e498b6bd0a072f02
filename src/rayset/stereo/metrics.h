#pragma once

#include <cstdint>

#include "rayset/core/image.h"

namespace rayset::stereo {

// Scores of a disparity map against ground truth (Table 5-1, Middlebury). Ground-truth pixels
// with a value ≤ 0 or not finite are unknown; disparity pixels that are not finite have no value.
// Occluded pixels are counted like any other, as in Table 5-1.
struct DisparityMetrics {
  std::int64_t known = 0;        // known ground-truth pixels in the region
  std::int64_t given = 0;        // of those, pixels with a disparity value
  std::int64_t given_error = 0;  // of those, |d − gt| > 1
  std::int64_t bad1 = 0;         // known pixels without a value or with |d − gt| > 1
  std::int64_t bad2 = 0;         // known pixels without a value or with |d − gt| > 2

  double density() const { return known ? double(given) / double(known) : 0.0; }
  // Table 5-1's e: the share of given values more than one pixel off.
  double error() const { return given ? double(given_error) / double(given) : 0.0; }
  double bad1_rate() const { return known ? double(bad1) / double(known) : 0.0; }
  double bad2_rate() const { return known ? double(bad2) / double(known) : 0.0; }
};

// Over the pixels with x ≥ min_x (the region of the issue: x at least the largest disparity
// searched, where every match lies inside the right image). Throws InputError for different sizes.
DisparityMetrics EvaluateDisparity(const ImageF& disparity_px, const ImageF& ground_truth_px,
                                   int min_x = 0);

// Colour-coded disparity in [min, max] (blue far, red near, black where no value), as RGB.
ImageU8 ColorizeDisparity(const ImageF& disparity_px, float min_disparity, float max_disparity);
// Reliability as grey, brighter for higher R' (saturating at `max_reliability`, black: no value).
ImageU8 ColorizeReliability(const ImageF& reliability, float max_reliability);
// Bad pixels (Fig. 5-7): white correct, red |d − gt| > 1, black no value, grey unknown truth.
ImageU8 BadPixelImage(const ImageF& disparity_px, const ImageF& ground_truth_px);

}  // namespace rayset::stereo
