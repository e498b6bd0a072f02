#include "rayset/stereo/census_transform.h"

#include <algorithm>
#include <bit>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::stereo {
namespace {

// Every row's codes, width per row.
std::vector<std::uint64_t> CensusTransform(const ImageU8& image, int radius_x, int radius_y) {
  std::vector<std::uint64_t> codes(std::size_t(image.width()) * image.height());
  CensusTransformRows(image, radius_x, radius_y, 0, image.height(), codes.data());
  return codes;
}

TEST(CensusTransformTest, CodesSayWhichNeighboursAreDarker) {
  // Intensities (one channel), centre 50 at (1, 1):
  //   10 60 50
  //   70 50 20
  //   50 90 40
  ImageU8 image(3, 3, 1);
  const int values[9] = {10, 60, 50, 70, 50, 20, 50, 90, 40};
  for (int i = 0; i < 9; ++i) image.at(i % 3, i / 3) = std::uint8_t(values[i]);
  const std::vector<std::uint64_t> census = CensusTransform(image, 1, 1);
  // Row-major neighbours, centre skipped, first neighbour in the highest bit:
  // 10 60 50 70 20 50 90 40 → darker: 1 0 0 0 1 0 0 1.
  EXPECT_EQ(census[1 * 3 + 1], 0b10001001u);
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
  EXPECT_EQ(CensusTransform(colour, 2, 1), CensusTransform(grey, 2, 1));
  // A constant image has no darker neighbour, borders included.
  EXPECT_EQ(CensusTransform(ImageU8(5, 5, 1, 9), 2, 2), std::vector<std::uint64_t>(25, 0));
}

// A chunk of rows alone sees the rows above and below it as the whole image does, borders
// replicated at the image's edges only.
TEST(CensusTransformTest, ChunksOfRowsAreTheImagesRows) {
  ImageU8 image(11, 9, 3);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 11; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = std::uint8_t((x * 53 + y * 29 + c * 7) % 251);
  const std::vector<std::uint64_t> all = CensusTransform(image, 4, 3);
  for (const auto& [begin, end] : {std::pair(0, 2), std::pair(2, 7), std::pair(7, 9)}) {
    std::vector<std::uint64_t> chunk(std::size_t(11) * (end - begin));
    CensusTransformRows(image, 4, 3, begin, end, chunk.data());
    EXPECT_TRUE(std::equal(chunk.begin(), chunk.end(), all.begin() + 11 * begin))
        << begin << " " << end;
  }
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
  std::uint64_t codes[16];
  EXPECT_THROW(CensusTransformRows(ImageU8(4, 4, 1), 4, 4, 0, 4, codes), InputError);
  EXPECT_THROW(CensusTransformRows(ImageU8(4, 4, 1), -1, 1, 0, 4, codes), InputError);
}

}  // namespace
}  // namespace rayset::stereo
