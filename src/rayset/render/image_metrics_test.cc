#include "rayset/render/image_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset {
namespace {

TEST(ImageMetrics, PsnrOfAKnownError) {
  ImageU8 a(8, 4, 3, 100), b(8, 4, 3, 100);
  EXPECT_TRUE(std::isinf(ImagePsnrDb(a, b)));
  // Every value off by 5: MSE 25.
  b.Fill(105);
  EXPECT_NEAR(ImagePsnrDb(a, b), 10 * std::log10(255.0 * 255.0 / 25.0), 1e-9);
  EXPECT_THROW(ImagePsnrDb(a, ImageU8(8, 5, 3)), InputError);
}

TEST(ImageMetrics, MaskedPsnrCountsOnlyTheMaskedPixels) {
  ImageU8 a(8, 4, 3, 100), b(8, 4, 3, 100), mask(8, 4, 1, 0);
  // Off by 5 in the left half, by 50 in the right half; the mask selects the left half.
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      for (int c = 0; c < 3; ++c) b.at(x, y, c) = x < 4 ? 105 : 150;
      mask.at(x, y) = x < 4 ? 1 : 0;
    }
  EXPECT_NEAR(ImagePsnrDb(a, b, &mask), 10 * std::log10(255.0 * 255.0 / 25.0), 1e-9);
  EXPECT_NEAR(ImagePsnrDb(a, b), 10 * std::log10(255.0 * 255.0 / ((25.0 + 2500.0) / 2)), 1e-9);
  mask.Fill(0);
  EXPECT_TRUE(std::isnan(ImagePsnrDb(a, b, &mask)));
  EXPECT_THROW(ImagePsnrDb(a, b, &a), InputError);  // a mask has one channel
}

TEST(ImageMetrics, SsimIsOneForIdenticalAndDropsWithStructure) {
  ImageU8 a(32, 32, 3), b(32, 32, 3);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      for (int c = 0; c < 3; ++c) {
        a.at(x, y, c) = std::uint8_t(((x / 4 + y / 4) % 2) * 200 + 20);
        b.at(x, y, c) = 120;
      }
  EXPECT_NEAR(ImageSsim(a, a), 1.0, 1e-9);
  // A flat image has the same mean but none of the structure: SSIM near 0.
  EXPECT_LT(ImageSsim(a, b), 0.1);
  // A constant offset keeps structure: SSIM stays high.
  ImageU8 c = a.Clone();
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      for (int k = 0; k < 3; ++k) c.at(x, y, k) = std::uint8_t(a.at(x, y, k) + 10);
  EXPECT_GT(ImageSsim(a, c), 0.95);
}

}  // namespace
}  // namespace rayset
