#include "rayset/stereo/unambiguous_matching.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "rayset/core/error.h"
#include "rayset/core/progress.h"
#include "rayset/stereo/disparity_index_image.h"
#include "rayset/stereo/relaxation.h"
#include "rayset/stereo/slant_gaps.h"

namespace rayset::stereo {
namespace {

// The relaxation of every scanline (ScanlineRelaxation): both views' confirmed matches and their
// R', or, with a fill, the left view completed (CompleteLeft) with its R' and the right view's
// matches alone, both in pixels (converted while each row is in the cache).
struct RelaxedScanlines {
  DisparityIndexImage left, right;  // without a fill
  ImageF left_px, right_px;         // with a fill
  ImageF left_reliability, right_reliability;
  std::vector<StageReport> stages;  // iterations: the most that any scanline took
};

// Relaxes each scanline as soon as its costs are computed (ForEachQuantizedCostRow), while they
// are in the cache: the disparity space is never held. Stage by stage over the whole image, the
// iterations of Aloe at half size read 1 GB of costs from memory. A scanline's stage ends as the
// schedule says, counting the scanline's pixels. `fill_discontinuity_cost` (≥ 0) also completes
// the left view (MatchDense).
RelaxedScanlines RelaxScanlines(const ImageU8& left, const ImageU8& right,
                                const UnambiguousMatchingOptions& options,
                                float fill_discontinuity_cost = -1) {
  const int width = left.width(), height = left.height();
  const RelaxationSchedule& schedule = options.schedule;
  const ScanlineRelaxation::Parameters parameters{
      width,
      options.cost.min_disparity,
      options.cost.num_disparities(),
      QuantizedCostPerCode(options.cost, left.channels()),
      schedule.occlusion_cost,
      schedule.reliability_tolerance};
  const bool fill = fill_discontinuity_cost >= 0;
  // Every row is written below, in parallel.
  const auto indices = [&] {
    return fill ? DisparityIndexImage() : DisparityIndexImage::Uninitialized(width, height, 1);
  };
  const auto floats = [&](bool wanted) {
    return wanted ? ImageF::Uninitialized(width, height, 1) : ImageF();
  };
  RelaxedScanlines out{indices(),     indices(), floats(fill), floats(fill), floats(true),
                       floats(!fill), {}};
  const std::size_t stages = schedule.discontinuity_costs.size();
  // Per stage and scanline: iterations, and matches after the stage.
  std::vector<int> iterations(stages * height);
  std::vector<std::int64_t> matches(stages * height);
  Progress progress("stereo matching", height);
  ForEachQuantizedCostRow(left, right, options.cost, [&](int y, const std::uint16_t* codes) {
    thread_local ScanlineRelaxation relaxation;
    relaxation.Reset(parameters, codes);
    std::int64_t matched = 0;
    for (std::size_t s = 0; s < stages; ++s) {
      const float lambda = schedule.discontinuity_costs[s];
      iterations[s * height + y] = RunRelaxationStage(schedule, width, [&] {
        const int confirmed = relaxation.Iterate(lambda, schedule.reliability_threshold);
        matched += confirmed;
        return confirmed;
      });
      matches[s * height + y] = matched;
    }
    const int min_d = options.cost.min_disparity;
    if (fill) {
      ToDisparityPx(relaxation.right().data(), width, min_d, out.right_px.row(y));
      thread_local std::vector<DisparityIndex> completed;
      completed.resize(width);
      relaxation.CompleteLeft(fill_discontinuity_cost, completed.data(),
                              out.left_reliability.row(y));
      ToDisparityPx(completed.data(), width, min_d, out.left_px.row(y));
    } else {
      std::copy(relaxation.right().begin(), relaxation.right().end(), out.right.row(y));
      std::copy(relaxation.left().begin(), relaxation.left().end(), out.left.row(y));
      std::copy(relaxation.left_reliability().begin(), relaxation.left_reliability().end(),
                out.left_reliability.row(y));
      std::copy(relaxation.right_reliability().begin(), relaxation.right_reliability().end(),
                out.right_reliability.row(y));
    }
    progress.Advance();
  });
  for (std::size_t s = 0; s < stages; ++s) {
    StageReport& stage = out.stages.emplace_back();
    stage.discontinuity_cost = schedule.discontinuity_costs[s];
    for (int y = 0; y < height; ++y) {
      stage.iterations = std::max(stage.iterations, iterations[s * height + y]);
      stage.matches += matches[s * height + y];
    }
  }
  return out;
}

}  // namespace

void UnambiguousMatchingOptions::Check(int image_width) const {
  cost.Check(image_width);
  schedule.Check();
}

StereoResult MatchUnambiguous(const ImageU8& left, const ImageU8& right,
                              const UnambiguousMatchingOptions& options) {
  options.Check(left.width());
  RelaxedScanlines relaxed = RelaxScanlines(left, right, options);
  StereoResult result;
  result.stages = std::move(relaxed.stages);
  result.left_reliability = std::move(relaxed.left_reliability);
  if (options.close_slant_gaps)
    result.closed_slant_gaps = CloseSlantGaps(relaxed.left, result.left_reliability, relaxed.right,
                                              relaxed.right_reliability);
  result.left_disparity_px = ToDisparityPx(relaxed.left, options.cost.min_disparity);
  result.right_disparity_px = ToDisparityPx(relaxed.right, options.cost.min_disparity);
  return result;
}

UnambiguousMatchingOptions DenseMatchingOptions::FastSchedule() {
  UnambiguousMatchingOptions options;
  options.schedule.discontinuity_costs = {0};
  options.schedule.max_iterations_per_stage = 1;
  options.schedule.reliability_threshold = 1;
  return options;
}

void DenseMatchingOptions::Check(int image_width) const {
  unambiguous.Check(image_width);
  CheckInput(fill_discontinuity_cost >= 0, "fill discontinuity cost {} must be >= 0",
             fill_discontinuity_cost);
}

StereoResult MatchDense(const ImageU8& left, const ImageU8& right,
                        const DenseMatchingOptions& options) {
  options.Check(left.width());
  RelaxedScanlines relaxed =
      RelaxScanlines(left, right, options.unambiguous, options.fill_discontinuity_cost);
  StereoResult result;
  result.stages = std::move(relaxed.stages);
  result.left_reliability = std::move(relaxed.left_reliability);
  result.left_disparity_px = std::move(relaxed.left_px);
  result.right_disparity_px = std::move(relaxed.right_px);
  return result;
}

}  // namespace rayset::stereo
