#include "rayset/render/image_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::render {
namespace {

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
}  // namespace rayset::render
