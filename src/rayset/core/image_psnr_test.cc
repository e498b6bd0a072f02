#include "rayset/core/image_psnr.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset {
namespace {

TEST(ImagePsnr, PsnrOfAKnownError) {
  ImageU8 a(8, 4, 3, 100), b(8, 4, 3, 100);
  EXPECT_TRUE(std::isinf(ImagePsnrDb(a, b)));
  // Every value off by 5: MSE 25.
  b.Fill(105);
  EXPECT_NEAR(ImagePsnrDb(a, b), 10 * std::log10(255.0 * 255.0 / 25.0), 1e-9);
  EXPECT_THROW(ImagePsnrDb(a, ImageU8(8, 5, 3)), InputError);
}

TEST(ImagePsnr, MaskedPsnrCountsOnlyTheMaskedPixels) {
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

}  // namespace
}  // namespace rayset
