#include "rayset/stereo/matching_cost.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::stereo {
namespace {

// A random-texture right image and the left image made from it by shifting `shift` pixels, so
// that d = shift everywhere (columns without a source keep the texture).
void ShiftedPair(int width, int height, int channels, int shift, ImageU8& left, ImageU8& right) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> value(0, 255);
  right = ImageU8(width, height, channels);
  left = ImageU8(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) right.at(x, y, c) = std::uint8_t(value(rng));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c)
        left.at(x, y, c) = x >= shift ? right.at(x - shift, y, c) : right.at(x, y, c);
}

MatchingCostOptions ColourOnly() {
  MatchingCostOptions options;
  options.colour_weight = 1;
  options.census_weight = 0;
  return options;
}

TEST(MatchingCostTest, TrueDisparityHasZeroCostAndOthersDoNot) {
  ImageU8 left, right;
  ShiftedPair(40, 6, 3, 5, left, right);
  for (const Dissimilarity dissimilarity :
       {Dissimilarity::kAbsoluteDifference, Dissimilarity::kBirchfieldTomasi}) {
    MatchingCostOptions options = ColourOnly();
    options.min_disparity = 2;
    options.max_disparity = 9;
    options.dissimilarity = dissimilarity;
    for (const int radius : {0, 1}) {
      options.window_radius = radius;
      const CostVolume volume = ComputeMatchingCost(left, right, options);
      ASSERT_EQ(volume.num_disparities(), 8);
      int wrong = 0;
      for (int y = 0; y < 6; ++y)
        for (int x = 12; x < 40; ++x) {
          EXPECT_EQ(volume.at(x, y, 5 - 2), 0.0f);
          int best = 0;
          for (int k = 1; k < 8; ++k)
            if (volume.at(x, y, k) < volume.at(x, y, best)) best = k;
          wrong += best != 3;
        }
      // Birchfield–Tomasi per pixel may tie on random texture; any window or AD may not.
      const bool may_tie = dissimilarity == Dissimilarity::kBirchfieldTomasi && radius == 0;
      EXPECT_LE(wrong, may_tie ? 6 * 28 / 4 : 0) << int(dissimilarity) << " radius " << radius;
    }
  }
}

// The census term and the default cost (colour and census) on the same pair: zero at the true
// disparity wherever the census windows of both pixels lie inside the shifted texture.
TEST(MatchingCostTest, CensusTermIsZeroOnlyAtTheTrueDisparity) {
  ImageU8 left, right;
  ShiftedPair(40, 8, 3, 5, left, right);
  MatchingCostOptions census_only;
  census_only.colour_weight = 0;
  for (const MatchingCostOptions& base : {census_only, MatchingCostOptions()}) {
    MatchingCostOptions options = base;
    options.min_disparity = 2;
    options.max_disparity = 9;
    const CostVolume volume = ComputeMatchingCost(left, right, options);
    for (int y = 0; y < 8; ++y)
      for (int x = 14; x < 34; ++x) {
        EXPECT_EQ(volume.at(x, y, 3), 0.0f) << x << " " << y;
        for (int k = 0; k < 8; ++k) {
          if (k == 3) continue;
          EXPECT_GT(volume.at(x, y, k), 0.0f) << x << " " << y << " " << k;
        }
      }
  }
}

// Census depends only on the order of intensities: a right camera with twice the gain and an
// offset still gives zero cost at the true disparity, where the colour term does not.
TEST(MatchingCostTest, CensusIgnoresGainAndOffset) {
  ImageU8 left, right;
  ShiftedPair(40, 8, 1, 5, left, right);
  for (ImageU8* image : {&left, &right})
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 40; ++x) image->at(x, y) = std::uint8_t(image->at(x, y) * 120 / 255);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 40; ++x) right.at(x, y) = std::uint8_t(2 * right.at(x, y) + 10);
  MatchingCostOptions census_only;
  census_only.colour_weight = 0;
  census_only.min_disparity = 3;
  census_only.max_disparity = 7;
  MatchingCostOptions colour = ColourOnly();
  colour.min_disparity = 3;
  colour.max_disparity = 7;
  const CostVolume census_costs = ComputeMatchingCost(left, right, census_only);
  const CostVolume colour_costs = ComputeMatchingCost(left, right, colour);
  double colour_sum = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 14; x < 34; ++x) {
      EXPECT_EQ(census_costs.at(x, y, 2), 0.0f);
      colour_sum += colour_costs.at(x, y, 2);
    }
  EXPECT_GT(colour_sum / (8 * 20), 5.0);
}

TEST(MatchingCostTest, BirchfieldTomasiIgnoresHalfPixelShiftsOfARamp) {
  // A linear ramp shifted by half a pixel: |ΔI| is half a step, Birchfield–Tomasi gives 0.
  ImageU8 left(16, 1, 1), right(16, 1, 1);
  for (int x = 0; x < 16; ++x) {
    right.at(x, 0) = std::uint8_t(10 * x);
    left.at(x, 0) = std::uint8_t(10 * x - 5 + (x == 0 ? 5 : 0));
  }
  MatchingCostOptions options;
  options.min_disparity = 0;
  options.max_disparity = 2;
  options.window_radius = 0;
  options.colour_weight = 1;
  options.census_weight = 0;
  options.dissimilarity = Dissimilarity::kBirchfieldTomasi;
  const CostVolume bt = ComputeMatchingCost(left, right, options);
  options.dissimilarity = Dissimilarity::kAbsoluteDifference;
  const CostVolume ad = ComputeMatchingCost(left, right, options);
  for (int x = 2; x < 15; ++x) {
    EXPECT_EQ(bt.at(x, 0, 0), 0.0f) << x;
    EXPECT_EQ(ad.at(x, 0, 0), 5.0f) << x;
  }
}

TEST(MatchingCostTest, CostsAreTruncatedAndOutsideMatchesCostTheTruncation) {
  ImageU8 left(10, 1, 1, 200), right(10, 1, 1, 0);
  MatchingCostOptions options = ColourOnly();
  options.min_disparity = 0;
  options.max_disparity = 4;
  options.window_radius = 0;
  options.truncation = 30;
  const CostVolume volume = ComputeMatchingCost(left, right, options);
  for (int x = 0; x < 10; ++x)
    for (int k = 0; k < 5; ++k) EXPECT_EQ(volume.at(x, 0, k), 30.0f);
  const ImageU8 same(10, 1, 1, 7);
  const CostVolume outside = ComputeMatchingCost(same, same, options);
  EXPECT_EQ(outside.at(1, 0, 1), 0.0f);
  EXPECT_EQ(outside.at(1, 0, 2), 30.0f);  // right pixel −1
  // With a census term, outside matches cost the most that any match can cost.
  options.colour_weight = 0.5f;
  options.census_weight = 0.25f;
  const CostVolume combined = ComputeMatchingCost(same, same, options);
  EXPECT_EQ(combined.at(1, 0, 2), 0.5f * 30 + 0.25f * 62);
}

// The 16-bit codes against the float volume: where the weights are whole multiples of one unit
// (the defaults: 0.05 per unit of the doubled colour sum, 4 units per census bit) the codes are
// the costs exactly, so the floats differ from them by their own rounding only, and every code
// is a whole number of box units; otherwise they are the floats rounded to the nearest code.
// The largest pixel cost (that of matches whose right pixel lies outside) is the largest code.
TEST(MatchingCostTest, QuantizedCostsAreTheFloatsToTheNearestCode) {
  ImageU8 left, right;
  struct Case {
    int channels;
    float truncation, colour_weight;
    bool exact;
    int window_radius = 2, width = 53, height = 9;
  };
  // Integer windows slide, so the radii and images shorter than a window matter.
  for (const Case c : {Case{3, 10, 0.3f, true}, Case{3, 40, 0.3f, true}, Case{1, 10, 0.3f, true},
                       Case{3, 10, 0.3137f, false}, Case{3, 10, 0.3f, true, 0},
                       Case{3, 10, 0.3f, true, 1}, Case{3, 10, 0.3f, true, 3},
                       Case{3, 10, 0.3f, true, 2, 21, 3}, Case{3, 10, 0.3f, true, 2, 23, 1}}) {
    ShiftedPair(c.width, c.height, c.channels, 4, left, right);
    MatchingCostOptions options;
    options.min_disparity = 1;
    options.max_disparity = 20;
    options.truncation = c.truncation;
    options.colour_weight = c.colour_weight;
    options.window_radius = c.window_radius;
    const CostVolume floats = ComputeMatchingCost(left, right, options);
    const float per_code = QuantizedCostPerCode(options, c.channels);
    // Defaults: 0.05 per unit over a 5 × 5 box, 8 codes per unit of the sum (25 · 308 · 8 ≤ 65535;
    // grey: 3 units per doubled level, truncated at 20, the same largest cost).
    if (c.truncation == 10 && c.exact && c.window_radius == 2) {
      EXPECT_FLOAT_EQ(per_code, 0.05f / (25 * 8));
    }
    if (!c.exact) {
      EXPECT_FLOAT_EQ(per_code, options.max_pixel_cost() / 65535);
    }
    std::vector<int> rows(c.height, 0);
    ForEachQuantizedCostRow(left, right, options, [&](int y, const std::uint16_t* codes) {
      ++rows[y];
      for (std::size_t i = 0; i < floats.row_size(); ++i) {
        const float error = std::abs(float(codes[i]) * per_code - floats.row(y)[i]);
        ASSERT_LE(error, c.exact ? 1e-5f : 0.51f * per_code) << "y " << y << " i " << i;
        if (c.exact && c.truncation == 10 && c.window_radius == 2) {
          ASSERT_EQ(codes[i] % 8, 0) << "y " << y << " i " << i;
        }
      }
      // Pixel 0: right pixel 0 − 20 lies outside.
      EXPECT_NEAR(float(codes[19]) * per_code, options.max_pixel_cost(), 1e-5f);
    });
    EXPECT_EQ(rows, std::vector<int>(c.height, 1));  // every row once
  }
  ShiftedPair(53, 9, 3, 4, left, right);
  EXPECT_THROW(ForEachQuantizedCostRow(left, ImageU8(52, 9, 3), MatchingCostOptions(),
                                       [](int, const std::uint16_t*) {}),
               InputError);
}

TEST(MatchingCostTest, RejectsBadInput) {
  const ImageU8 a(20, 10, 3), b(21, 10, 3), grey(20, 10, 1);
  MatchingCostOptions options;
  options.min_disparity = 0;
  options.max_disparity = 8;
  EXPECT_THROW(ComputeMatchingCost(a, b, options), InputError);
  EXPECT_THROW(ComputeMatchingCost(a, grey, options), InputError);
  EXPECT_THROW(ComputeMatchingCost(ImageU8(), a, options), InputError);
  options.min_disparity = 8;
  EXPECT_THROW(ComputeMatchingCost(a, a, options), InputError);
  options.min_disparity = 0;
  options.max_disparity = 20;
  EXPECT_THROW(ComputeMatchingCost(a, a, options), InputError);
  options.max_disparity = 8;
  options.census_radius_x = 5;  // 11 × 7 − 1 = 76 bits
  EXPECT_THROW(ComputeMatchingCost(a, a, options), InputError);
  options.census_radius_x = 4;
  options.colour_weight = 0;
  options.census_weight = 0;
  EXPECT_THROW(ComputeMatchingCost(a, a, options), InputError);
}

}  // namespace
}  // namespace rayset::stereo
