// The quality targets on Middlebury 2006 Aloe at half size, against its ground truth:
// the set-up of bench/stereo_compare (641×555 area-resized, GT/2, disparities 16–111, region
// x ≥ 111), which measures the time as well.
#include <filesystem>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "rayset/core/image.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/test_data.h"
#include "rayset/stereo/metrics.h"
#include "rayset/stereo/unambiguous_matching.h"

namespace rayset::stereo {
namespace {

// Where Debian's opencv-doc installs Aloe (scripts/packages.txt).
const std::string kAloeDir = "/usr/share/doc/opencv-doc/examples/data";
constexpr int kMinDisparity = 16, kMaxDisparity = 111;

struct AloeHalf {
  ImageU8 left, right;
  ImageF ground_truth;
};

AloeHalf LoadAloeHalf() {
  const auto half = [](const ImageU8& image, int interpolation) {
    cv::Mat out;
    cv::resize(ToMat(image), out, cv::Size(image.width() / 2, image.height() / 2), 0, 0,
               interpolation);
    return FromMat<std::uint8_t>(out);
  };
  AloeHalf aloe;
  aloe.left = half(ReadImageRgb(kAloeDir + "/aloeL.jpg"), cv::INTER_AREA);
  aloe.right = half(ReadImageRgb(kAloeDir + "/aloeR.jpg"), cv::INTER_AREA);
  // GT/2 at half size; nearest keeps the unknown pixels (0) unknown.
  const ImageU8 gt = ReadImageGray(kAloeDir + "/aloeGT.png");
  cv::Mat gt_px;
  ToMat(gt).convertTo(gt_px, CV_32F, 0.5);
  cv::resize(gt_px, gt_px, cv::Size(gt.width() / 2, gt.height() / 2), 0, 0, cv::INTER_NEAREST);
  aloe.ground_truth = FromMat<float>(gt_px);
  return aloe;
}

TEST(MiddleburyAloeTest, UnambiguousAndDenseModesMeetTheTargetsAgainstGroundTruth) {
  RAYSET_SKIP_WITHOUT_DATA(std::filesystem::exists(kAloeDir + "/aloeGT.png"), "opencv-doc's Aloe");
  const AloeHalf aloe = LoadAloeHalf();
  ASSERT_EQ(aloe.left.width(), 641);
  UnambiguousMatchingOptions options;
  options.cost.min_disparity = kMinDisparity;
  options.cost.max_disparity = kMaxDisparity;
  const DisparityMetrics unambiguous =
      EvaluateDisparity(MatchUnambiguous(aloe.left, aloe.right, options).left_disparity_px,
                        aloe.ground_truth, kMaxDisparity);
  EXPECT_GE(unambiguous.density(), 0.80);
  EXPECT_LE(unambiguous.error(), 0.015);

  // The dense mode's default schedule (7.53 % on record), and the unambiguous mode's (7.44 %).
  DenseMatchingOptions dense_options;
  dense_options.unambiguous.cost = options.cost;
  const std::pair<RelaxationSchedule, double> schedules[] = {
      {dense_options.unambiguous.schedule, 0.08}, {options.schedule, 0.08}};
  for (const auto& [schedule, bad1] : schedules) {
    dense_options.unambiguous.schedule = schedule;
    const DisparityMetrics dense =
        EvaluateDisparity(MatchDense(aloe.left, aloe.right, dense_options).left_disparity_px,
                          aloe.ground_truth, kMaxDisparity);
    EXPECT_EQ(dense.density(), 1.0);
    EXPECT_LE(dense.bad1_rate(), bad1);
  }
}

}  // namespace
}  // namespace rayset::stereo
