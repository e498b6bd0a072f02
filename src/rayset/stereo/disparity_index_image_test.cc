#include "rayset/stereo/disparity_index_image.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rayset::stereo {
namespace {

TEST(DisparityIndexImageTest, PixelsAreTheMinimumPlusTheIndexAndInfinityWhereNone) {
  DisparityIndexImage index(3, 2, 1, kNoDisparity);
  index.at(0, 0) = 0;
  index.at(2, 0) = 5;
  index.at(1, 1) = 95;
  const ImageF px = ToDisparityPx(index, 16);
  EXPECT_EQ(px.at(0, 0), 16.0f);
  EXPECT_EQ(px.at(2, 0), 21.0f);
  EXPECT_EQ(px.at(1, 1), 111.0f);
  for (const auto& [x, y] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{2, 1}})
    EXPECT_TRUE(std::isinf(px.at(x, y)) && px.at(x, y) > 0) << x << ", " << y;
}

}  // namespace
}  // namespace rayset::stereo
