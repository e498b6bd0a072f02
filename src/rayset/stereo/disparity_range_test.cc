#include "rayset/stereo/disparity_range.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/camera_rig.h"
#include "rayset/scene/default_scene.h"

namespace rayset::stereo {
namespace {

// The quantiles q and 1 − q of the finite, positive values of `gt`.
std::pair<double, double> Quantiles(const ImageF& gt, double q) {
  std::vector<float> values;
  for (int y = 0; y < gt.height(); ++y)
    for (int x = 0; x < gt.width(); ++x)
      if (std::isfinite(gt.at(x, y)) && gt.at(x, y) > 0) values.push_back(gt.at(x, y));
  std::sort(values.begin(), values.end());
  return {values[std::size_t(q * double(values.size() - 1))],
          values[std::size_t((1 - q) * double(values.size() - 1))]};
}

// The estimate covers all but the extreme 0.5 % of the true disparities at either end, and is
// not much wider than they are.
void ExpectCovers(const DisparityRangeEstimate& estimate, const ImageF& gt, double gt_max) {
  const auto [low, high] = Quantiles(gt, 0.005);
  std::printf("%s; ground truth %.1f–%.1f px (0.5 %% quantiles), at most %.1f\n",
              estimate.Describe().c_str(), low, high, gt_max);
  EXPECT_LE(estimate.min_disparity, low);
  EXPECT_GE(estimate.max_disparity, high);
  EXPECT_LE(estimate.max_disparity, 1.35 * gt_max + 6);
  EXPECT_GE(estimate.min_disparity, 0.5 * low - 6);
}

double MaxFinite(const ImageF& image) {
  double max = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (std::isfinite(image.at(x, y))) max = std::max(max, double(image.at(x, y)));
  return max;
}

TEST(DisparityRange, AloeAtHalfSizeAgainstItsGroundTruth) {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data";
  if (!std::filesystem::exists(dir + "/aloeGT.png")) GTEST_SKIP() << "opencv-doc is missing";
  const auto half = [](const ImageU8& image) {
    cv::Mat out;
    cv::resize(ToMat(image), out, cv::Size(image.width() / 2, image.height() / 2), 0, 0,
               cv::INTER_AREA);
    return FromMat<std::uint8_t>(out);
  };
  const ImageU8 left = half(ReadImageRgb(dir + "/aloeL.jpg"));
  const ImageU8 right = half(ReadImageRgb(dir + "/aloeR.jpg"));
  const ImageU8 gt8 = ReadImageGray(dir + "/aloeGT.png");
  cv::Mat gt_px;
  ToMat(gt8).convertTo(gt_px, CV_32F, 0.5);
  const ImageF gt = FromMat<float>(gt_px);  // full-size GT/2: the same values as at half size
  const DisparityRangeEstimate estimate =
      EstimateDisparityRange({{&left, &right}}, left.width() - 1);
  ExpectCovers(estimate, gt, MaxFinite(gt));
}

// Two cameras of the scene module's built-in scene, 0.25 m apart: disparities f · b / z from
// the ray-traced depth.
TEST(DisparityRange, RayTracedPairAgainstItsTrueDisparities) {
  const scene::SceneSetup setup = scene::MakeDefaultScene();
  scene::CameraRigOptions rig_options;
  rig_options.cols = 2;
  rig_options.rows = 1;
  rig_options.spacing_m = 0.25;
  rig_options.width = 320;
  rig_options.height = 240;
  rig_options.focal_px = 280;
  rig_options.target = setup.view_target;
  rig_options.distance_m = setup.view_distance_m;
  const scene::CameraRig rig = scene::MakeCameraRig(rig_options);
  std::vector<ImageU8> images;
  ImageF gt;
  for (const PinholeCamera& camera : rig.cameras) {
    const scene::RenderedView view = scene::RenderPinhole(setup.scene, camera, {});
    images.push_back(LinearToSrgb8(view.color));
    if (gt.empty()) {
      gt = ImageF(view.depth_z.width(), view.depth_z.height(), 1);
      for (int y = 0; y < gt.height(); ++y)
        for (int x = 0; x < gt.width(); ++x)
          gt.at(x, y) = float(rig_options.focal_px * rig.baseline_m / view.depth_z.at(x, y));
    }
  }
  const DisparityRangeEstimate estimate =
      EstimateDisparityRange({{&images[0], &images[1]}}, images[0].width() - 1);
  ExpectCovers(estimate, gt, MaxFinite(gt));
}

TEST(DisparityRange, ImagesWithoutTextureAreAnError) {
  const ImageU8 flat(160, 120, 3, 128);
  try {
    EstimateDisparityRange({{&flat, &flat}}, 159);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too little texture"), std::string::npos) << e.what();
  }
}

TEST(DisparityRange, MatchesPilingUpAtAnEndAreCountedAndNamed) {
  ImageF map(10, 10, 1, 5.f);
  map.at(0, 0) = 31;
  map.at(1, 0) = 30.5f;
  map.at(2, 0) = std::numeric_limits<float>::infinity();
  map.at(3, 0) = 4;
  const RangeEndCounts counts = CountRangeEnds({map}, 4, 31);
  EXPECT_EQ(counts.values, 99);
  EXPECT_EQ(counts.at_max, 2);
  EXPECT_EQ(counts.at_min, 97);  // the 96 fives and the 4
  const std::vector<std::string> lines = RangeEndWarnings(counts, 4, 31, 0.01);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("2.0 % of the matches lie at the range's end (disparity ≥ 30 of 4–31)"),
            std::string::npos)
      << lines[0];
  // A range from 0 has no lower end to pile up at.
  EXPECT_EQ(CountRangeEnds({map}, 0, 31).at_min, 0);
  EXPECT_TRUE(RangeEndWarnings(CountRangeEnds({map}, 0, 40), 0, 40, 0.01).empty());
}

}  // namespace
}  // namespace rayset::stereo
