#pragma once

#include <cstdint>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/stereo/matching_cost.h"
#include "rayset/stereo/relaxation_schedule.h"

namespace rayset::stereo {

// Unambiguous two-view matching (§5.3.1): relaxation (§5.3) in stages under the strong
// consistency constraint, with a fixed high reliability threshold and a discontinuity cost that
// grows from stage to stage, so that support from reliable matches propagates into weakly or
// periodically textured areas without lowering the threshold.
struct UnambiguousMatchingOptions {
  MatchingCostOptions cost;
  // §5.4.2's schedule (λ = 0, 1, 2, threshold 2) with a reliability tolerance of 1, which
  // matches the error criterion |d − d_true| > 1: on Aloe at half size it took the unambiguous
  // matches from 72 % to 78 % density at about the same error. Occlusion cost 4.2: on Aloe at
  // half size (slant gaps closed) 3, 4, 4.2, 4.5 and 5 gave 73.8 %, 79.5 %, 80.4 %, 81.4 % and
  // 82.9 % density at 0.86 %, 1.34 %, 1.47 %, 1.67 % and 1.94 % error (docs/stereo.md).
  RelaxationSchedule schedule{.reliability_tolerance = 1, .occlusion_cost = 4.2f};
  // Close the one-pixel gaps that the one-to-one matching leaves on slanted surfaces
  // (slant_gaps.h): on Aloe at half size they add 1.5 % density at the same error.
  bool close_slant_gaps = true;

  // Throws InputError for bad cost options or a bad schedule (RelaxationSchedule::Check).
  void Check(int image_width) const;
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

// Dense two-view matching: unambiguous matches, then the rest of the left view filled by the
// reliability DP with the unambiguous matches as ground control points (§5.2.3), whose
// minimum-cost path reaches every pixel; the disparity space then holds the occlusion costs of
// the confirmed matches, so occluded pixels take the background disparity.
struct DenseMatchingOptions {
  // The relaxation whose matches the fill starts from: by default the unambiguous options with
  // one iteration of one stage at λ = 0 and threshold 1 (FastSchedule). The fill needs many
  // matches more than the last few reliable ones: on Aloe at half size (docs/stereo.md) bad-1
  // 7.5 %, against 10.0 % at threshold 2 and 7.4 % for the unambiguous mode's schedule (λ = 0,
  // 1, 2, up to 8 iterations each, threshold 2) in 3.4 times as long; at full size 12.5 %
  // against 16.3 % and 12.3 %; on the scene module's camera field 2.4–2.7 % against 2.5–2.8 %
  // and 2.4–2.7 %.
  UnambiguousMatchingOptions unambiguous = FastSchedule();
  // λ of the filling pass, in cost units: far larger than the last stage's, so that the fill
  // follows the confirmed matches rather than the costs of the ambiguous pixels (Aloe at half
  // size: λ = 8, 16, 32, 64, 128 gave bad-1 13.6 %, 11.1 %, 8.9 %, 7.6 %, 7.3 %).
  float fill_discontinuity_cost = 64;
  void Check(int image_width) const;

  // UnambiguousMatchingOptions with one iteration of one stage at λ = 0, threshold 1.
  static UnambiguousMatchingOptions FastSchedule();
};

// A full solution of the left view (the right view keeps its unambiguous matches only).
StereoResult MatchDense(const ImageU8& left, const ImageU8& right,
                        const DenseMatchingOptions& options);

}  // namespace rayset::stereo
