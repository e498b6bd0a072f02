#include "rayset/stereo/unambiguous_matching.h"

#include <limits>

#include "rayset/core/error.h"
#include "rayset/core/progress.h"
#include "rayset/stereo/relaxation.h"
#include "rayset/stereo/reliability_dp.h"
#include "rayset/stereo/slant_gaps.h"

namespace rayset::stereo {
namespace {

ImageF ToDisparityPx(const DisparityIndexImage& index, int min_disparity) {
  ImageF out(index.width(), index.height(), 1, std::numeric_limits<float>::infinity());
  for (int y = 0; y < index.height(); ++y)
    for (int x = 0; x < index.width(); ++x)
      if (index.at(x, y) != kNoDisparity) out.at(x, y) = float(min_disparity + index.at(x, y));
  return out;
}

std::int64_t CountMatches(const DisparityIndexImage& index) {
  std::int64_t n = 0;
  for (int y = 0; y < index.height(); ++y)
    for (int x = 0; x < index.width(); ++x) n += index.at(x, y) != kNoDisparity;
  return n;
}

}  // namespace

void UnambiguousMatchingOptions::Check(int image_width) const {
  cost.Check(image_width);
  CheckInput(!discontinuity_costs.empty(), "the schedule of discontinuity costs is empty");
  for (const float lambda : discontinuity_costs)
    CheckInput(lambda >= 0, "discontinuity cost {} must be >= 0", lambda);
  CheckInput(occlusion_cost >= 0, "occlusion cost {} must be >= 0", occlusion_cost);
  ReliabilityDp::CheckTolerance(reliability_tolerance);
  CheckInput(max_iterations_per_stage > 0, "iterations per stage {} must be positive",
             max_iterations_per_stage);
  CheckInput(converged_fraction >= 0 && converged_fraction <= 1,
             "converged fraction {} must lie in [0, 1]", converged_fraction);
}

namespace {

// §5.3.1: the stages of relaxation with a growing discontinuity cost.
std::vector<StageReport> RunStages(BinocularRelaxation& relaxation,
                                   const UnambiguousMatchingOptions& options) {
  std::vector<StageReport> stages;
  const std::int64_t pixels = std::int64_t(relaxation.left().width()) * relaxation.left().height();
  Progress progress("stereo matching", std::int64_t(options.discontinuity_costs.size()) *
                                           options.max_iterations_per_stage);
  for (const float lambda : options.discontinuity_costs) {
    StageReport stage{lambda, 0, 0};
    while (stage.iterations < options.max_iterations_per_stage) {
      ++stage.iterations;
      progress.Advance();
      const std::int64_t confirmed = relaxation.Iterate(lambda, options.reliability_threshold);
      if (confirmed == 0 || double(confirmed) < options.converged_fraction * double(pixels)) break;
    }
    progress.Advance(options.max_iterations_per_stage - stage.iterations);
    stage.matches = CountMatches(relaxation.left());
    stages.push_back(stage);
  }
  return stages;
}

}  // namespace

StereoResult MatchUnambiguous(const ImageU8& left, const ImageU8& right,
                              const UnambiguousMatchingOptions& options) {
  options.Check(left.width());
  BinocularRelaxation relaxation(ComputeMatchingCost(left, right, options.cost),
                                 options.occlusion_cost, options.reliability_tolerance);
  StereoResult result;
  result.stages = RunStages(relaxation, options);
  DisparityIndexImage left_index = relaxation.left().Clone();
  DisparityIndexImage right_index = relaxation.right().Clone();
  result.left_reliability = relaxation.left_reliability().Clone();
  if (options.close_slant_gaps) {
    ImageF right_reliability = relaxation.right_reliability().Clone();
    result.closed_slant_gaps =
        CloseSlantGaps(left_index, result.left_reliability, right_index, right_reliability);
  }
  result.left_disparity_px = ToDisparityPx(left_index, options.cost.min_disparity);
  result.right_disparity_px = ToDisparityPx(right_index, options.cost.min_disparity);
  return result;
}

void DenseMatchingOptions::Check(int image_width) const {
  unambiguous.Check(image_width);
  CheckInput(fill_discontinuity_cost >= 0, "fill discontinuity cost {} must be >= 0",
             fill_discontinuity_cost);
}

StereoResult MatchDense(const ImageU8& left, const ImageU8& right,
                        const DenseMatchingOptions& options) {
  options.Check(left.width());
  const UnambiguousMatchingOptions& u = options.unambiguous;
  BinocularRelaxation relaxation(ComputeMatchingCost(left, right, u.cost), u.occlusion_cost,
                                 u.reliability_tolerance);
  StereoResult result;
  result.stages = RunStages(relaxation, u);
  const DisparityIndexImage full =
      relaxation.CompleteLeft(options.fill_discontinuity_cost, result.left_reliability);
  result.left_disparity_px = ToDisparityPx(full, u.cost.min_disparity);
  result.right_disparity_px = ToDisparityPx(relaxation.right(), u.cost.min_disparity);
  return result;
}

}  // namespace rayset::stereo
