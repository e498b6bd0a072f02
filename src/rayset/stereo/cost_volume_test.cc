#include "rayset/stereo/cost_volume.h"

#include <random>

#include <gtest/gtest.h>

namespace rayset::stereo {
namespace {

// SkewedRow against its definition, on sizes that fill no vector tile exactly and on one that
// fills them all.
TEST(CostVolumeTest, SkewedRowIsTheRightViewsLayout) {
  struct Size {
    int width, min_disparity, num_disparities;
  };
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> uniform(0.0f, 10.0f);
  for (const Size size :
       {Size{37, 0, 5}, Size{70, 3, 21}, Size{64, 16, 32}, Size{130, 7, 48}, Size{9, 2, 7}}) {
    CostVolume volume(size.width, 2, size.min_disparity, size.num_disparities);
    for (int y = 0; y < 2; ++y)
      for (std::size_t i = 0; i < volume.row_size(); ++i) volume.row(y)[i] = uniform(rng);
    std::vector<float> skewed(volume.row_size());
    volume.SkewedRow(1, -1.0f, skewed.data());
    for (int q = 0; q < size.width; ++q)
      for (int k = 0; k < size.num_disparities; ++k) {
        const int x = q + size.min_disparity + k;
        const float expected = x < size.width ? volume.at(x, 1, k) : -1.0f;
        ASSERT_EQ(skewed[std::size_t(q) * size.num_disparities + k], expected)
            << "width " << size.width << " q " << q << " k " << k;
      }
  }
}

}  // namespace
}  // namespace rayset::stereo
