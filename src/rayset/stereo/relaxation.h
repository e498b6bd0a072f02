#pragma once

#include <cstdint>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/stereo/cost_volume.h"
#include "rayset/stereo/matching_cost.h"

namespace rayset::stereo {

using DisparityIndexImage = Image<DisparityIndex>;

// Enforcing consistency through relaxation (§5.3) for a rectified pair, whose two views share an
// image plane with the warping function w^{L,R}(x, d) = x − d. Each iteration has three steps:
//  1. match suggestion: the reliability thresholding process (§5.2) on every scanline of both
//     views, the confirmed matches serving as ground control points;
//  2. match validation by the strong consistency constraint (Eq. 5-1): a match suggested in one
//     view is confirmed when the other view suggests the same match;
//  3. disparity-space update by the weak consistency constraint (Eq. 5-2): for every new match,
//     the matches that would occlude it (its inhibition zone: the same left or right pixel at a
//     larger disparity) become +inf, the matches it occludes (its occlusion zone: the same pixel
//     at a smaller disparity) cost the occlusion cost.
// Matches are only ever added, so the process converges.
//
// Step 3 writes nothing: a cell <p, j> of one view pairs p with one pixel of the other view, and
// only that pixel's match (its occlusion or inhibition zone) or p's own changes it. A matched p
// is a ground control point, whose costs the DP does not read, so the updated disparity space of
// a scanline follows from the original costs and the other view's matches when it is needed.
class BinocularRelaxation {
 public:
  // The 16-bit costs (ComputeQuantizedMatchingCost) halve the memory and the reads of the two
  // volumes it holds. `occlusion_cost` is also the cost of a right pixel's matches whose left
  // pixel lies outside the image; `reliability_tolerance` is that of ReliabilityDp::Solve.
  BinocularRelaxation(QuantizedCostVolume disparity_space, float occlusion_cost,
                      int reliability_tolerance);

  // One iteration; returns the number of matches confirmed by it. Scanlines, and ranges between
  // ground control points, in which nothing changed since the last iteration with the same
  // parameters are not solved again (their suggestions would be the same).
  std::int64_t Iterate(float discontinuity_cost, float reliability_threshold);

  // A full solution of the left view: on every scanline the minimum-cost path of the current
  // disparity space, the confirmed matches serving as ground control points; `reliability`
  // receives R' of each value.
  DisparityIndexImage CompleteLeft(float discontinuity_cost, ImageF& reliability) const;

  // Confirmed matches (G_L, G_R) as disparity indices, kNoDisparity elsewhere, and the
  // approximate reliability R' each had when it was confirmed.
  const DisparityIndexImage& left() const { return left_; }
  const DisparityIndexImage& right() const { return right_; }
  const ImageF& left_reliability() const { return left_reliability_; }
  const ImageF& right_reliability() const { return right_reliability_; }

 private:
  // Steps 1–3 on scanline y; returns the number of new matches.
  int IterateRow(int y, float discontinuity_cost, float reliability_threshold);

  CostVolume16 space_;  // the original costs, never written (see above)
  // The same costs in the right view's layout (SkewedRow): gathering the diagonals for every
  // scanline of every iteration took as long as both DPs.
  CostVolume16 right_space_;
  float cost_per_code_;
  float occlusion_cost_;
  int tolerance_;
  DisparityIndexImage left_, right_;
  ImageF left_reliability_, right_reliability_;
  // Step 1's output per view for the current parameters: on every scanline the best path and
  // R', and which pixels' costs or ground control changed since their range was last solved.
  struct Suggestions {
    DisparityIndexImage path;
    ImageF reliability;
    Image<std::uint8_t> changed;
  };
  Suggestions left_suggestions_, right_suggestions_;
  std::vector<std::uint8_t> row_changed_;
  float last_discontinuity_cost_ = -1;
  float last_threshold_ = -1;
};

}  // namespace rayset::stereo
