#pragma once

#include <cstdint>
#include <functional>

#include "rayset/core/image.h"
#include "rayset/stereo/cost_volume.h"

namespace rayset::stereo {

// Matching cost of a pixel, computed once per pair (§5.4.1: "the matching costs need to be
// calculated only once when the reliability thresholding process is used in relaxation"): a
// truncated colour dissimilarity plus a census term, averaged over a small window.
enum class Dissimilarity {
  kAbsoluteDifference,  // |I_L(x) − I_R(x − d)|
  kBirchfieldTomasi,    // sampling-insensitive: distance to the half-pixel interpolated range
};

struct MatchingCostOptions {
  // Inclusive range of disparities searched, in pixels (d = x_left − x_right).
  int min_disparity = 0;
  int max_disparity = 63;

  // Colour term: the dissimilarity in 8-bit intensity levels, averaged over the channels and
  // truncated, so that occlusions and specular highlights do not dominate a window, times its
  // weight.
  Dissimilarity dissimilarity = Dissimilarity::kBirchfieldTomasi;
  float truncation = 10;
  float colour_weight = 0.3f;
  // Census term: the Hamming distance of the census codes of the two pixels (census_transform.h)
  // times its weight (0: none). Colour alone confuses the periodic background and the weakly
  // textured leaves of Middlebury Aloe; with this term (and a reliability tolerance of 1) the
  // unambiguous matches at half size went from 64 % density at 1.4 % error to 78 % at 1.4 %
  // (docs/stereo.md).
  float census_weight = 0.2f;
  int census_radius_x = 4;  // 9 × 7 window: 62 bits
  int census_radius_y = 3;

  // Radius of the square box over which pixel costs are averaged (0: per pixel). A 5×5 window
  // (radius 2) suppresses JPEG and sensor noise without blurring depth edges much.
  int window_radius = 2;

  int num_disparities() const { return max_disparity - min_disparity + 1; }
  // The largest cost of a pixel, which is also the cost of a match whose right pixel lies
  // outside the image.
  float max_pixel_cost() const;
  // Throws InputError for an empty range, negative truncation, weights or radii, no term, a
  // census window over 64 bits, or (given the image width) a range wider than the image.
  void Check(int image_width) const;
};

// The disparity space of the pair: cost of left pixel x matching right pixel x − d. The images
// must have the same size and channel count (1 or 3).
CostVolume ComputeMatchingCost(const ImageU8& left, const ImageU8& right,
                               const MatchingCostOptions& options);

// The same costs as 16-bit codes, cost = code · QuantizedCostPerCode(options, channels): half
// the memory and the reads of the floats. Where the weights are small whole multiples of one
// unit (the defaults are), the codes are the costs exactly, computed in integers (a code is
// 1/4000 of a cost unit for the defaults); else the floats rounded to the nearest of 65535 codes
// up to max_pixel_cost(). Either way far below any cost difference the relaxation compares (on
// Aloe the maps move by a few ties, docs/stereo.md). Streamed a row at a time, so that a
// consumer of rows that are independent problems never holds the volume: consume(y, codes)
// receives row y (width × D codes in the layout of CostVolume::row, valid during the call only)
// on a worker thread, each thread's rows in increasing order.
float QuantizedCostPerCode(const MatchingCostOptions& options, int channels);
void ForEachQuantizedCostRow(const ImageU8& left, const ImageU8& right,
                             const MatchingCostOptions& options,
                             const std::function<void(int y, const std::uint16_t* codes)>& consume);

}  // namespace rayset::stereo
