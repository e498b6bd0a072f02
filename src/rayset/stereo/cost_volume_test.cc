#include "rayset/stereo/cost_volume.h"

#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace rayset::stereo {
namespace {

// SkewRow against its definition, for floats and 16-bit codes, on sizes that fill no vector
// tile exactly and on ones that fill them all.
template <typename Cost>
void ExpectSkewRowIsTheRightViewsLayout() {
  struct Size {
    int width, min_disparity, num_disparities;
  };
  std::mt19937 rng(2);
  for (const Size size : {Size{37, 0, 5}, Size{70, 3, 21}, Size{64, 16, 32}, Size{130, 7, 48},
                          Size{9, 2, 7}, Size{96, 5, 64}}) {
    const int num_d = size.num_disparities;
    std::vector<Cost> row(std::size_t(size.width) * num_d);
    for (Cost& cost : row) cost = Cost(rng() % 60000);
    const Cost outside = Cost(65535);
    // The whole row, and ranges of right pixels [first, end) that start and end inside and
    // outside whole tiles.
    const int w = size.width;
    for (const auto& [first, end] : {std::pair{0, -1}, std::pair{w / 3, -1}, std::pair{5, w - 3},
                                     std::pair{w - 1, w}, std::pair{0, w / 2}}) {
      std::vector<Cost> skewed(row.size(), Cost(1));
      SkewRow(row.data(), w, size.min_disparity, num_d, outside, skewed.data(), first, end);
      for (int q = first; q < (end < 0 ? w : end); ++q)
        for (int k = 0; k < num_d; ++k) {
          const int x = q + size.min_disparity + k;
          const Cost expected = x < w ? row[std::size_t(x) * num_d + k] : outside;
          ASSERT_EQ(skewed[std::size_t(q) * num_d + k], expected)
              << "width " << w << " [" << first << ", " << end << ") q " << q << " k " << k;
        }
    }
  }
}

TEST(CostVolumeTest, SkewRowIsTheRightViewsLayout) {
  ExpectSkewRowIsTheRightViewsLayout<float>();
  ExpectSkewRowIsTheRightViewsLayout<std::uint16_t>();
}

TEST(CostVolumeTest, SkewedRowIsItsRowSkewed) {
  CostVolume volume(40, 2, 3, 18);
  for (int y = 0; y < 2; ++y)
    for (std::size_t i = 0; i < volume.row_size(); ++i) volume.row(y)[i] = float(y * 1000 + i);
  std::vector<float> expected(volume.row_size()), skewed(volume.row_size());
  SkewRow(volume.row(1), 40, 3, 18, -1.0f, expected.data());
  volume.SkewedRow(1, -1.0f, skewed.data());
  EXPECT_EQ(skewed, expected);
}

}  // namespace
}  // namespace rayset::stereo
