#include "rayset/core/image.h"

#include <gtest/gtest.h>

namespace rayset {
namespace {

TEST(ImageTest, ViewSharesMemoryAndCloneDoesNot) {
  ImageF image(6, 4, 2, 1.f);
  ImageF view = image.View(2, 1, 3, 2);
  view.at(0, 0, 1) = 7.f;
  EXPECT_EQ(image.at(2, 1, 1), 7.f);
  EXPECT_FALSE(view.contiguous());
  ImageF copy = image.Clone();
  copy.at(2, 1, 1) = 9.f;
  EXPECT_EQ(image.at(2, 1, 1), 7.f);
  EXPECT_THROW(image.View(4, 0, 3, 1), InputError);
}

TEST(ImageTest, BilinearIsExactAtCentresAndLinearBetween) {
  // f(x, y) = 3x + 5y on pixel centres: bilinear interpolation reproduces it exactly inside.
  ImageF image(5, 4, 1);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) image.at(x, y) = 3.f * (x + 0.5f) + 5.f * (y + 0.5f);
  float value = 0;
  image.SampleBilinear(2.5, 1.5, &value);
  EXPECT_FLOAT_EQ(value, 3 * 2.5 + 5 * 1.5);
  image.SampleBilinear(1.8, 2.25, &value);
  EXPECT_NEAR(value, 3 * 1.8 + 5 * 2.25, 1e-5);
  // Outside the outermost centres the border is extended.
  image.SampleBilinear(-3.0, 0.1, &value);
  EXPECT_FLOAT_EQ(value, 3 * 0.5 + 5 * 0.5);
}

TEST(ImageTest, MatViewsAreZeroCopyBothWays) {
  cv::Mat mat(3, 4, CV_8UC3, cv::Scalar(1, 2, 3));
  ImageU8 image = FromMat<std::uint8_t>(mat);
  EXPECT_EQ(image.width(), 4);
  EXPECT_EQ(image.channels(), 3);
  image.at(1, 2, 0) = 200;
  EXPECT_EQ(mat.at<cv::Vec3b>(2, 1)[0], 200);
  cv::Mat back = ToMat(image);
  EXPECT_EQ(back.data, mat.data);
  EXPECT_THROW(FromMat<float>(mat), InputError);

  // A view of a sub-rectangle keeps its row stride in the cv::Mat header.
  ImageU8 sub = image.View(1, 1, 2, 2);
  cv::Mat sub_mat = ToMat(sub);
  EXPECT_EQ(sub_mat.step[0], mat.step[0]);
  EXPECT_EQ(sub_mat.at<cv::Vec3b>(1, 0)[0], 200);
}

TEST(ImageTest, ViewOutlivesTheMatItCameFrom) {
  ImageF image;
  {
    cv::Mat mat(2, 2, CV_32FC1, cv::Scalar(4.f));
    image = FromMat<float>(mat);
  }
  EXPECT_EQ(image.at(1, 1), 4.f);
}

}  // namespace
}  // namespace rayset
