#include "rayset/core/image_metrics.h"

#include <array>
#include <cmath>
#include <cstdint>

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

// SSIM computed the long way, as Wang et al. define it, to check ImageSsim against: at every
// pixel, the Gaussian-weighted means, variances and covariance over the 11 × 11 window, the
// image mirrored at its borders as BORDER_REFLECT mirrors it (…cba|abc…|…cba); one channel.
double SsimByDefinition(const ImageU8& a, const ImageU8& b, int channel) {
  std::array<double, 11> w{};
  double total = 0;
  for (int i = 0; i < 11; ++i) total += w[i] = std::exp(-(i - 5) * (i - 5) / (2 * 1.5 * 1.5));
  for (double& v : w) v /= total;
  auto reflect = [](int i, int n) {
    while (i < 0 || i >= n) i = i < 0 ? -i - 1 : 2 * n - i - 1;
    return i;
  };
  const double c1 = 6.5025, c2 = 58.5225;  // (0.01 · 255)², (0.03 · 255)²
  double sum = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      double mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
      for (int dy = 0; dy < 11; ++dy) {
        for (int dx = 0; dx < 11; ++dx) {
          const int sx = reflect(x + dx - 5, a.width()), sy = reflect(y + dy - 5, a.height());
          const double weight = w[dx] * w[dy];
          const double va = a.at(sx, sy, channel), vb = b.at(sx, sy, channel);
          mx += weight * va;
          my += weight * vb;
          xx += weight * va * va;
          yy += weight * vb * vb;
          xy += weight * va * vb;
        }
      }
      const double sxx = xx - mx * mx, syy = yy - my * my, sxy = xy - mx * my;
      sum += (2 * mx * my + c1) * (2 * sxy + c2) / ((mx * mx + my * my + c1) * (sxx + syy + c2));
    }
  }
  return sum / (double(a.width()) * a.height());
}

TEST(ImageSsim, ConstantImagesFollowTheLuminanceTerm) {
  // Constant images have no variance: SSIM = (2 μa μb + C1) / (μa² + μb² + C1) at every pixel.
  const ImageU8 a(16, 12, 3, 100), b(16, 12, 3, 120);
  const double c1 = (0.01 * 255) * (0.01 * 255);
  EXPECT_NEAR(ImageSsim(a, b), (2 * 100.0 * 120 + c1) / (100.0 * 100 + 120.0 * 120 + c1), 1e-9);
  EXPECT_NEAR(ImageSsim(a, b), 0.983611, 1e-6);
  EXPECT_NEAR(ImageSsim(a, a), 1.0, 1e-12);
}

TEST(ImageSsim, NegatedStructureIsAntiCorrelated) {
  // b = 255 − a on a checkerboard of 8 × 8 squares of 55 and 200: the covariance is negative
  // wherever a window holds an edge.
  ImageU8 a(24, 20, 1), b(24, 20, 1);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 24; ++x) {
      a.at(x, y) = std::uint8_t(((x / 8 + y / 8) % 2) ? 200 : 55);
      b.at(x, y) = std::uint8_t(255 - a.at(x, y));
    }
  EXPECT_NEAR(ImageSsim(a, b), SsimByDefinition(a, b, 0), 1e-9);
  EXPECT_LT(ImageSsim(a, b), 0);  // anti-correlated structure
}

TEST(ImageSsim, MatchesTheDefinitionOnStructuredColourImages) {
  ImageU8 a(29, 23, 3), b(29, 23, 3);
  std::uint32_t state = 12345;
  auto next = [&] { return (state = state * 1664525u + 1013904223u) >> 24; };
  for (int y = 0; y < 23; ++y)
    for (int x = 0; x < 29; ++x)
      for (int c = 0; c < 3; ++c) {
        a.at(x, y, c) = std::uint8_t(((x / 4 + y / 3) % 2) * 150 + 40 * c + next() % 30);
        b.at(x, y, c) = std::uint8_t(std::min<int>(255, a.at(x, y, c) / 2 + 60 + next() % 50));
      }
  const double reference =
      (SsimByDefinition(a, b, 0) + SsimByDefinition(a, b, 1) + SsimByDefinition(a, b, 2)) / 3;
  EXPECT_NEAR(ImageSsim(a, b), reference, 1e-9);
  EXPECT_GT(reference, 0.2);
  EXPECT_LT(reference, 0.95);
}

TEST(ImageSsim, SsimIsOneForIdenticalAndDropsWithStructure) {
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
  EXPECT_THROW(ImageSsim(a, ImageU8(32, 31, 3)), InputError);
}

}  // namespace
}  // namespace rayset
