#include "rayset/stereo/metrics.h"

#include <limits>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::stereo {
namespace {

TEST(MetricsTest, CountsDensityErrorAndBadPixelsByHand) {
  const float inf = std::numeric_limits<float>::infinity();
  ImageF gt(5, 1, 1), d(5, 1, 1);
  const float g[5] = {10, 10, 10, 0, 10};      // pixel 3 unknown
  const float v[5] = {10.5f, 12, inf, 3, 13};  // ok, bad-1 only, missing, ignored, bad-2
  for (int x = 0; x < 5; ++x) {
    gt.at(x, 0) = g[x];
    d.at(x, 0) = v[x];
  }
  const DisparityMetrics m = EvaluateDisparity(d, gt);
  EXPECT_EQ(m.known, 4);
  EXPECT_EQ(m.given, 3);
  EXPECT_EQ(m.given_error, 2);
  EXPECT_EQ(m.bad1, 3);
  EXPECT_EQ(m.bad2, 2);
  EXPECT_DOUBLE_EQ(m.density(), 0.75);
  const DisparityMetrics right_part = EvaluateDisparity(d, gt, 2);
  EXPECT_EQ(right_part.known, 2);
  EXPECT_EQ(right_part.given, 1);
  const ImageU8 bad = BadPixelImage(d, gt);
  EXPECT_EQ(bad.at(0, 0, 0), 255);
  EXPECT_EQ(bad.at(1, 0, 1), 0);  // red
  EXPECT_EQ(bad.at(2, 0, 0), 0);  // black
  EXPECT_EQ(bad.at(3, 0, 0), 128);
  EXPECT_THROW(EvaluateDisparity(d, ImageF(4, 1, 1)), InputError);
}

}  // namespace
}  // namespace rayset::stereo
