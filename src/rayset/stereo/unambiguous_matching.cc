#include "rayset/stereo/unambiguous_matching.h"

#include <limits>

#include "rayset/core/error.h"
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
  schedule.Check();
}

namespace {

std::vector<StageReport> RunStages(BinocularRelaxation& relaxation,
                                   const RelaxationSchedule& schedule) {
  const DisparityIndexImage& left = relaxation.left();
  return RunRelaxationStages(
      schedule, std::int64_t(left.width()) * left.height(), "stereo matching",
      [&](float lambda) { return relaxation.Iterate(lambda, schedule.reliability_threshold); },
      [&] { return CountMatches(left); });
}

}  // namespace

StereoResult MatchUnambiguous(const ImageU8& left, const ImageU8& right,
                              const UnambiguousMatchingOptions& options) {
  options.Check(left.width());
  BinocularRelaxation relaxation(ComputeQuantizedMatchingCost(left, right, options.cost),
                                 options.schedule.occlusion_cost,
                                 options.schedule.reliability_tolerance);
  StereoResult result;
  result.stages = RunStages(relaxation, options.schedule);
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
  BinocularRelaxation relaxation(ComputeQuantizedMatchingCost(left, right, u.cost),
                                 u.schedule.occlusion_cost, u.schedule.reliability_tolerance);
  StereoResult result;
  result.stages = RunStages(relaxation, u.schedule);
  const DisparityIndexImage full =
      relaxation.CompleteLeft(options.fill_discontinuity_cost, result.left_reliability);
  result.left_disparity_px = ToDisparityPx(full, u.cost.min_disparity);
  result.right_disparity_px = ToDisparityPx(relaxation.right(), u.cost.min_disparity);
  return result;
}

}  // namespace rayset::stereo
