#include "rayset/stereo/cost_volume.h"

#include <random>

#include <gtest/gtest.h>

namespace rayset::stereo {
namespace {

// SkewedRow against its definition, for floats and 16-bit codes, on sizes that fill no vector
// tile exactly and on ones that fill them all.
template <typename Cost>
void ExpectSkewedRowIsTheRightViewsLayout() {
  struct Size {
    int width, min_disparity, num_disparities;
  };
  std::mt19937 rng(2);
  for (const Size size : {Size{37, 0, 5}, Size{70, 3, 21}, Size{64, 16, 32}, Size{130, 7, 48},
                          Size{9, 2, 7}, Size{96, 5, 64}}) {
    BasicCostVolume<Cost> volume(size.width, 2, size.min_disparity, size.num_disparities);
    for (int y = 0; y < 2; ++y)
      for (std::size_t i = 0; i < volume.row_size(); ++i) volume.row(y)[i] = Cost(rng() % 60000);
    std::vector<Cost> skewed(volume.row_size());
    const Cost outside = Cost(65535);
    volume.SkewedRow(1, outside, skewed.data());
    for (int q = 0; q < size.width; ++q)
      for (int k = 0; k < size.num_disparities; ++k) {
        const int x = q + size.min_disparity + k;
        const Cost expected = x < size.width ? volume.at(x, 1, k) : outside;
        ASSERT_EQ(skewed[std::size_t(q) * size.num_disparities + k], expected)
            << "width " << size.width << " q " << q << " k " << k;
      }
  }
}

TEST(CostVolumeTest, SkewedRowIsTheRightViewsLayout) {
  ExpectSkewedRowIsTheRightViewsLayout<float>();
  ExpectSkewedRowIsTheRightViewsLayout<std::uint16_t>();
}

}  // namespace
}  // namespace rayset::stereo
