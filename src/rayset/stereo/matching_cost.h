#pragma once

#include "rayset/core/image.h"
#include "rayset/stereo/cost_volume.h"

namespace rayset::stereo {

// Per-pixel colour dissimilarity of a match, computed once per pair (§5.4.1: "the matching costs
// need to be calculated only once when the reliability thresholding process is used in
// relaxation"). Units: 8-bit intensity levels, averaged over the channels.
enum class Dissimilarity {
  kAbsoluteDifference,  // |I_L(x) − I_R(x − d)|
  kBirchfieldTomasi,    // sampling-insensitive: distance to the half-pixel interpolated range
};

struct MatchingCostOptions {
  // Inclusive range of disparities searched, in pixels (d = x_left − x_right).
  int min_disparity = 0;
  int max_disparity = 63;
  Dissimilarity dissimilarity = Dissimilarity::kBirchfieldTomasi;
  // Each pixel's dissimilarity is truncated at this many intensity levels before aggregation,
  // so that occlusions and specular highlights do not dominate a window. Matches whose right
  // pixel lies outside the image cost this much too. 10 rather than 20: on Aloe at half size
  // the unambiguous matches' error fell from 2.8 % to 2.5 % at the same density (docs/stereo.md).
  float truncation = 10;
  // Radius of the square box over which truncated dissimilarities are averaged (0: per pixel).
  // A 5×5 window (radius 2) suppresses JPEG and sensor noise without blurring depth edges much.
  int window_radius = 2;

  int num_disparities() const { return max_disparity - min_disparity + 1; }
  // Throws InputError for an empty range, negative truncation or radius, or (given the image
  // width) a range wider than the image.
  void Check(int image_width) const;
};

// The disparity space of the pair: cost of left pixel x matching right pixel x − d. The images
// must have the same size and channel count (1 or 3).
CostVolume ComputeMatchingCost(const ImageU8& left, const ImageU8& right,
                               const MatchingCostOptions& options);

}  // namespace rayset::stereo
