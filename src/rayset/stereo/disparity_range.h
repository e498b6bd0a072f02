#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rayset/core/image.h"

namespace rayset::stereo {

// The disparity range a matcher must search, found from the data: sparse matches between
// rectified pairs. Corners of the left view (Shi–Tomasi) are searched along their row of the
// right view (± a row: the epipolar constraint of a rectified pair) over every disparity the
// image allows, by normalised cross-correlation of a small patch; a match is kept when it
// passes a ratio test against every other disparity and the search back from the right view
// returns to the corner. The extremes of their disparities that several matches support,
// widened by a margin, are the range. A user who must otherwise guess --max-disp gets one that
// covers the scene: a range that is too short costs far more (the matches of nearer surfaces
// are lost) than one that is too long (time, a few more ambiguous matches).
struct DisparityRangeOptions {
  // Corners searched per pair, at most.
  int max_features = 1500;
  // The correlation of a kept match is at least this, and 1 − correlation below `ratio` times
  // that of the best match more than 2 px away (Lowe's ratio test on the correlation).
  double min_score = 0.8;
  double ratio = 0.6;
  // Epipolar constraint: the match lies within this many rows of the corner's.
  double max_row_offset_px = 1;
  // An extreme counts when at least this many matches lie within 1 px of it (a lone wrong
  // match does not set the range).
  int min_support = 3;
  // The extremes leave out this fraction of the matches at either end: look-alike structures
  // (two corners of a room, a window's repeated frames) pass the tests together along a whole
  // edge. On Aloe 3 % of the matches lie on the nearest leaves.
  double outlier_fraction = 0.005;
  // Fewer matches than this over all pairs: the images have too little texture to tell.
  int min_matches = 12;
  // The supported extremes are widened by margin_px + margin_fraction · extreme, outward.
  double margin_px = 3;
  double margin_fraction = 0.15;

  // Throws InputError for a non-positive feature count, support or minimum, a ratio outside
  // (0, 1], a score of 1 or more, or a negative tolerance or margin.
  void Check() const;
};

// A rectified pair: `left`'s pixel (x, y) sees what `right` sees at (x − d, y). Both views
// must have one size; one or three channels.
struct RectifiedPairView {
  const ImageU8* left = nullptr;
  const ImageU8* right = nullptr;
  // Optional: non-zero where the left view holds data (a pair resampled into a common image
  // plane has empty margins, whose edges would make corners that match anything's edge).
  const ImageU8* left_valid = nullptr;
};

struct DisparityRangeEstimate {
  // The range to search, inclusive, in pixels.
  int min_disparity = 0;
  int max_disparity = 0;
  // The supported extremes of the matches' disparities, before the margin.
  double low_px = 0;
  double high_px = 0;
  // Matches kept, over all pairs.
  std::int64_t matches = 0;
  // One line for reports: "disparity range 0–41 px from 812 sparse matches (4–35 px)".
  std::string Describe() const;
};

// The disparities of the sparse matches of one pair.
std::vector<float> SparseMatchDisparities(const RectifiedPairView& pair,
                                          const DisparityRangeOptions& options = {});

// The range of the sparse matches of all `pairs`, clamped to [0, largest_allowed]. Throws
// InputError ("too little texture …") when they give fewer than options.min_matches matches.
DisparityRangeEstimate EstimateDisparityRange(const std::vector<RectifiedPairView>& pairs,
                                              int largest_allowed,
                                              const DisparityRangeOptions& options = {});

// How many finite values of `maps` lie at either end of the range searched: within one pixel of
// min_disparity (only counted when it is above 0) or of max_disparity. When many do, the scene
// likely holds disparities beyond the range.
struct RangeEndCounts {
  std::int64_t values = 0;
  std::int64_t at_min = 0;
  std::int64_t at_max = 0;
};
RangeEndCounts CountRangeEnds(const std::vector<ImageF>& maps, int min_disparity,
                              int max_disparity);

// A warning line when more than `fraction` of the values lie at an end of the range (one end
// named per line; empty when neither does): "warning: 3.1 % of the matches lie at the range's
// end (disparity ≥ 30 of 0–31): the scene may need a larger --max-disp".
std::vector<std::string> RangeEndWarnings(const RangeEndCounts& counts, int min_disparity,
                                          int max_disparity, double fraction = 0.005);

}  // namespace rayset::stereo
