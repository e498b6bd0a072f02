#include "rayset/spiral/spiral_compress.h"

#include <random>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::spiral {
namespace {

// Images whose pixels take at most `colours` values (a palette reproduces them exactly).
std::vector<ImageU8> FewColourImages(int colours, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::array<std::uint8_t, 3>> table(colours);
  for (auto& c : table)
    for (auto& v : c) v = std::uint8_t(rng() % 256);
  std::vector<ImageU8> images;
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{17, 9}, {32, 32}, {5, 40}}) {
    ImageU8& image = images.emplace_back(w, h, 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const auto& c = table[rng() % colours];
        std::copy(c.begin(), c.end(), image.pixel(x, y));
      }
  }
  return images;
}

double MeanSquaredError(const std::vector<ImageU8>& a, const std::vector<ImageU8>& b) {
  double sum = 0;
  std::int64_t count = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int y = 0; y < a[i].height(); ++y)
      for (int x = 0; x < 3 * a[i].width(); ++x, ++count) {
        const double d = double(a[i].row(y)[x]) - b[i].row(y)[x];
        sum += d * d;
      }
  return sum / double(count);
}

std::vector<int> Widths(const std::vector<ImageU8>& images) {
  std::vector<int> out;
  for (const ImageU8& image : images) out.push_back(image.width());
  return out;
}
std::vector<int> Heights(const std::vector<ImageU8>& images) {
  std::vector<int> out;
  for (const ImageU8& image : images) out.push_back(image.height());
  return out;
}

TEST(SpiralCompress, RawRoundTripsExactly) {
  const std::vector<ImageU8> images = FewColourImages(1000, 1);
  const VdCode code = EncodeRaw(images);
  EXPECT_EQ(code.bytes(), (17 * 9 + 32 * 32 + 5 * 40) * 3);
  EXPECT_EQ(MeanSquaredError(images, Decode(code, Widths(images), Heights(images))), 0);
}

TEST(SpiralCompress, PaletteIsExactForFewColoursAndAThirdTheSize) {
  const std::vector<ImageU8> images = FewColourImages(40, 2);
  const VdCode code = EncodePalette(images, {});
  EXPECT_EQ(code.bytes(), 17 * 9 + 32 * 32 + 5 * 40 + 256 * 3);
  EXPECT_EQ(MeanSquaredError(images, Decode(code, Widths(images), Heights(images))), 0);
}

TEST(SpiralCompress, VqStoresOneBytePerBlockAndApproximates) {
  // Smooth images: 2 × 2 blocks of a gradient are well represented by 256 codewords.
  std::vector<ImageU8> images;
  ImageU8& image = images.emplace_back(63, 41, 3);
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 63; ++x) {
      image.at(x, y, 0) = std::uint8_t(4 * x);
      image.at(x, y, 1) = std::uint8_t(6 * y);
      image.at(x, y, 2) = 128;
    }
  const VdCode code = EncodeVq(images, {});
  EXPECT_EQ(code.bytes(), 32 * 21 + 256 * 12);
  const double mse = MeanSquaredError(images, Decode(code, Widths(images), Heights(images)));
  EXPECT_LT(mse, 30);  // PSNR above 33 dB
}

TEST(SpiralCompress, DecodeRejectsMismatchedSizes) {
  const std::vector<ImageU8> images = FewColourImages(10, 3);
  const VdCode code = EncodePalette(images, {});
  EXPECT_THROW(Decode(code, {17, 32}, {9, 32}), InputError);
  EXPECT_THROW(Decode(code, {17, 32, 6}, {9, 32, 40}), InputError);
}

}  // namespace
}  // namespace rayset::spiral
