#include "rayset/stereo/census_transform.h"

#include <bit>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::stereo {
namespace {

TEST(CensusTransformTest, CodesSayWhichNeighboursAreDarker) {
  // Intensities (one channel), centre 50 at (1, 1):
  //   10 60 50
  //   70 50 20
  //   50 90 40
  ImageU8 image(3, 3, 1);
  const int values[9] = {10, 60, 50, 70, 50, 20, 50, 90, 40};
  for (int i = 0; i < 9; ++i) image.at(i % 3, i / 3) = std::uint8_t(values[i]);
  const CensusImage census = CensusTransform(image, 1, 1);
  // Row-major neighbours, centre skipped, first neighbour in the highest bit:
  // 10 60 50 70 20 50 90 40 → darker: 1 0 0 0 1 0 0 1.
  EXPECT_EQ(census.at(1, 1), 0b10001001u);
  EXPECT_EQ(CensusBits(1, 1), 8);
  EXPECT_EQ(CensusBits(4, 3), 62);
}

TEST(CensusTransformTest, SumsChannelsAndReplicatesBorders) {
  ImageU8 colour(4, 2, 3, 0), grey(4, 2, 1, 0);
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 2; ++y) {
      const int v = (x * 37 + y * 91) % 80;
      grey.at(x, y) = std::uint8_t(3 * v);
      for (int c = 0; c < 3; ++c) colour.at(x, y, c) = std::uint8_t(v);
    }
  const CensusImage a = CensusTransform(colour, 2, 1), b = CensusTransform(grey, 2, 1);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(a.at(x, y), b.at(x, y)) << x << " " << y;
  // A constant image has no darker neighbour, borders included.
  const CensusImage flat = CensusTransform(ImageU8(5, 5, 1, 9), 2, 2);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(flat.at(x, y), 0u);
}

TEST(CensusTransformTest, InsideBitsLeaveOutNeighboursBeyondTheBorders) {
  // The 3×3 example above: column 0 of a 3-wide image has no left neighbours (bits of
  // neighbours 0, 3 and 5: 10000000, 00010000, 00000100).
  EXPECT_EQ(CensusInsideBits(0, 3, 1, 1), 0b01101011u);
  EXPECT_EQ(CensusInsideBits(1, 3, 1, 1), 0b11111111u);
  EXPECT_EQ(CensusInsideBits(2, 3, 1, 1), 0b11010110u);
  // The 9 × 7 window: all 62 bits in the interior, 5 columns of 7 less the centre at x = 0.
  EXPECT_EQ(CensusInsideBits(10, 40, 4, 3), (std::uint64_t(1) << 62) - 1);
  EXPECT_EQ(std::popcount(CensusInsideBits(0, 40, 4, 3)), 5 * 7 - 1);
}

TEST(CensusTransformTest, RejectsWindowsOver64Bits) {
  EXPECT_THROW(CensusTransform(ImageU8(4, 4, 1), 4, 4), InputError);
  EXPECT_THROW(CensusTransform(ImageU8(4, 4, 1), -1, 1), InputError);
}

}  // namespace
}  // namespace rayset::stereo
