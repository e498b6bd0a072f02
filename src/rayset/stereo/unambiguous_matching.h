#pragma once

#include <cstdint>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/stereo/matching_cost.h"

namespace rayset::stereo {

// Unambiguous two-view matching (§5.3.1): relaxation (§5.3) in stages under the strong
// consistency constraint, with a fixed high reliability threshold and a discontinuity cost that
// grows from stage to stage, so that support from reliable matches propagates into weakly or
// periodically textured areas without lowering the threshold.
struct UnambiguousMatchingOptions {
  MatchingCostOptions cost;
  // λ of each stage, in cost units (§5.4.2: three stages, λ = 0, 1, 2).
  std::vector<float> discontinuity_costs = {0, 1, 2};
  // Reliability threshold on R' (Fig. 5-4), the same in every stage (§5.4.2: 2).
  float reliability_threshold = 2;
  // Alternate paths count only where they leave the best path by more than this many
  // disparities (ReliabilityDp::Solve; 0: Fig. 5-4 exactly). 1 matches the error criterion
  // |d − d_true| > 1: on Aloe at half size it took the unambiguous matches from 72 % to 78 %
  // density at about the same error (docs/stereo.md).
  int reliability_tolerance = 1;
  // Iterations per stage at most; a stage also ends when an iteration adds no match (§5.3.1:
  // "normally takes three to five iterations").
  int max_iterations_per_stage = 8;
  // A stage also ends when an iteration confirms fewer matches than this share of the pixels:
  // after three to five iterations (§5.3.1) each further one adds a tail of a few hundred
  // matches along occlusion edges that hardly changes density or error (Aloe, docs/stereo.md).
  float converged_fraction = 0.001f;
  // Cost given to the matches in a confirmed match's occlusion zone (§5.3, disparity-space
  // update); the thesis gives no value. Somewhat below the cost of a poor match: an occluded
  // pixel takes a background match only when it is a good one. It trades density for accuracy:
  // on Aloe at half size (slant gaps closed) 3, 4, 4.2, 4.5 and 5 gave 73.8 %, 79.5 %, 80.4 %,
  // 81.4 % and 82.9 % density at 0.86 %, 1.34 %, 1.47 %, 1.67 % and 1.94 % error
  // (docs/stereo.md).
  float occlusion_cost = 4.2f;
  // Close the one-pixel gaps that the one-to-one matching leaves on slanted surfaces
  // (slant_gaps.h): on Aloe at half size they add 1.5 % density at the same error.
  bool close_slant_gaps = true;

  // Throws InputError for an empty schedule, a negative λ or occlusion cost, no iterations, or
  // a converged fraction outside [0, 1].
  void Check(int image_width) const;
};

struct StageReport {
  float discontinuity_cost = 0;
  int iterations = 0;
  std::int64_t matches = 0;  // confirmed matches in the left view after the stage
};

struct StereoResult {
  // Disparities in pixels of the left and right images, +inf where no value.
  ImageF left_disparity_px, right_disparity_px;
  // Approximate reliability R' of each value (+inf at values that no alternate path contests).
  ImageF left_reliability;
  std::vector<StageReport> stages;
  // Pixels of both views given a value by CloseSlantGaps (unambiguous mode).
  std::int64_t closed_slant_gaps = 0;
};

// The partial solution of both views; every value is strongly consistent, except those that
// close slant gaps (when the option is set), which lie within one disparity of two that are.
StereoResult MatchUnambiguous(const ImageU8& left, const ImageU8& right,
                              const UnambiguousMatchingOptions& options);

// Dense two-view matching: the unambiguous matches, then the rest of the left view filled by the
// reliability DP with the unambiguous matches as ground control points (§5.2.3), whose
// minimum-cost path reaches every pixel; the disparity space then holds the occlusion costs of
// the confirmed matches, so occluded pixels take the background disparity.
struct DenseMatchingOptions {
  UnambiguousMatchingOptions unambiguous;
  // λ of the filling pass, in cost units: far larger than the last stage's, so that the fill
  // follows the confirmed matches rather than the costs of the ambiguous pixels (Aloe at half
  // size: λ = 8, 16, 32, 64, 128 gave bad-1 13.6 %, 11.1 %, 8.9 %, 7.6 %, 7.3 %).
  float fill_discontinuity_cost = 64;
  void Check(int image_width) const;
};

// A full solution of the left view (the right view keeps its unambiguous matches only).
StereoResult MatchDense(const ImageU8& left, const ImageU8& right,
                        const DenseMatchingOptions& options);

}  // namespace rayset::stereo
