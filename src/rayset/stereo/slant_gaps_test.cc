#include "rayset/stereo/slant_gaps.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/stereo/metrics.h"
#include "rayset/stereo/unambiguous_matching.h"

namespace rayset::stereo {
namespace {

constexpr DisparityIndex kNo = kNoDisparity;

// One-row views from the given indices, with the reliabilities 1, 2, 3, ...
struct Row {
  DisparityIndexImage view;
  ImageF reliability;
};
Row MakeRow(const std::vector<DisparityIndex>& indices) {
  Row row{DisparityIndexImage(int(indices.size()), 1, 1), ImageF(int(indices.size()), 1, 1)};
  for (int x = 0; x < int(indices.size()); ++x) {
    row.view.at(x, 0) = indices[x];
    row.reliability.at(x, 0) = float(x + 1);
  }
  return row;
}

TEST(SlantGapsTest, ClosesOnlyGapsBetweenNeighboursOneDisparityApart) {
  // Left view: 5 _ 6 is a gap (the neighbours match adjacent right pixels); 5 _ 5, 6 _ 5,
  // 5 _ 7 and gaps two wide are not. Right view: the step goes the other way.
  Row left = MakeRow({5, kNo, 6, 6, kNo, 6, 7, kNo, 6, 3, kNo, 5, 8, kNo, kNo, 9});
  Row right = MakeRow({7, kNo, 6, 4, kNo, 5, kNo, 9});
  EXPECT_EQ(CloseSlantGaps(left.view, left.reliability, right.view, right.reliability), 2);
  const std::vector<DisparityIndex> left_closed = {5, 5, 6,   6, kNo, 6,   7,   kNo,
                                                   6, 3, kNo, 5, 8,   kNo, kNo, 9};
  for (int x = 0; x < 16; ++x) EXPECT_EQ(left.view.at(x, 0), left_closed[x]) << x;
  EXPECT_EQ(left.reliability.at(1, 0), 1.0f);  // the smaller of the neighbours' 1 and 3
  const std::vector<DisparityIndex> right_closed = {7, 6, 6, 4, kNo, 5, kNo, 9};
  for (int q = 0; q < 8; ++q) EXPECT_EQ(right.view.at(q, 0), right_closed[q]) << q;
}

// A plane slanted in depth, seen by a rectified pair: left pixel x has disparity
// 4 + kSlope · x, and both views sample one smooth texture exactly there (linear interpolation of
// random values 1.5 pixels apart), so the right view is compressed by kSlope against the left.
constexpr float kSlope = 0.1f;
struct SlantedPair {
  ImageU8 left, right;
  ImageF truth;
};
SlantedPair MakeSlantedPair(int width, int height) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(0, 255);
  const int knots = int(width / 1.5f) + 4;
  std::vector<float> texture(std::size_t(knots) * height * 3);
  for (float& v : texture) v = value(rng);
  const auto sample = [&](float u, int y, int c) {
    const float t = u / 1.5f;
    const int i = std::min(int(t), knots - 2);
    const float f = t - float(i);
    const float* k = texture.data() + (std::size_t(y) * knots + i) * 3 + c;
    return std::uint8_t(std::lround((1 - f) * k[0] + f * k[3]));
  };
  SlantedPair pair{ImageU8(width, height, 3), ImageU8(width, height, 3), ImageF(width, height, 1)};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      // Right pixel x sees the surface point u with u − (4 + kSlope · u) = x.
      const float u_right = (float(x) + 4) / (1 - kSlope);
      for (int c = 0; c < 3; ++c) {
        pair.left.at(x, y, c) = sample(float(x), y, c);
        pair.right.at(x, y, c) = sample(u_right, y, c);
      }
      pair.truth.at(x, y) = 4 + kSlope * float(x);
    }
  return pair;
}

TEST(SlantGapsTest, ClosedPixelsOfASlantedPlaneLieWithinOneOfTheTruth) {
  const SlantedPair pair = MakeSlantedPair(160, 40);
  UnambiguousMatchingOptions options;
  options.cost.min_disparity = 0;
  options.cost.max_disparity = 23;
  options.close_slant_gaps = false;
  const StereoResult open = MatchUnambiguous(pair.left, pair.right, options);
  options.close_slant_gaps = true;
  const StereoResult closed = MatchUnambiguous(pair.left, pair.right, options);

  const DisparityMetrics before = EvaluateDisparity(open.left_disparity_px, pair.truth, 23);
  const DisparityMetrics after = EvaluateDisparity(closed.left_disparity_px, pair.truth, 23);
  // The disparity grows by one every 10 pixels; each step leaves one pixel without a match.
  EXPECT_GE(after.given - before.given, before.known / 20) << before.given << " " << after.given;
  EXPECT_GT(closed.closed_slant_gaps, after.given - before.given);  // the right view too
  int closed_left = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 23; x < 160; ++x) {
      const float was = open.left_disparity_px.at(x, y), is = closed.left_disparity_px.at(x, y);
      if (std::isfinite(was)) {
        EXPECT_EQ(is, was) << x << "," << y;  // matches are kept as they were
      } else if (std::isfinite(is)) {
        ++closed_left;
        EXPECT_LE(std::abs(is - pair.truth.at(x, y)), 1.0f) << x << "," << y;
      }
    }
  EXPECT_EQ(closed_left, after.given - before.given);
  EXPECT_LE(before.error(), 0.01) << before.error();
}

}  // namespace
}  // namespace rayset::stereo
