#include "rayset/stereo/unambiguous_matching.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/stereo/metrics.h"

namespace rayset::stereo {
namespace {

// A random-dot stereogram: background at disparity 4, a square at disparity 12 in front of it.
// The left view is rendered from a texture on each surface, so the occluded strip left of the
// square is visible in the left image only; `truth` holds the left view's disparities.
struct RandomDotPair {
  ImageU8 left, right;
  ImageF truth;
};

RandomDotPair MakeRandomDots(int width, int height) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> value(0, 255);
  ImageU8 background(width + 32, height, 3), square(width + 32, height, 3);
  for (ImageU8* texture : {&background, &square})
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width + 32; ++x)
        for (int c = 0; c < 3; ++c) texture->at(x, y, c) = std::uint8_t(value(rng));
  const int x0 = width / 3, x1 = 2 * width / 3, y0 = height / 4, y1 = 3 * height / 4;
  RandomDotPair pair{ImageU8(width, height, 3), ImageU8(width, height, 3),
                     ImageF(width, height, 1)};
  // A view at offset `shift` (0: left, 1: right) sees surface point u at u − shift · d.
  for (int view = 0; view < 2; ++view)
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        // The square (in left coordinates [x0, x1)) is in front.
        const int u_square = x + view * 12;
        const bool on_square = y >= y0 && y < y1 && u_square >= x0 && u_square < x1;
        const ImageU8& texture = on_square ? square : background;
        const int u = on_square ? u_square : x + view * 4;
        ImageU8& image = view == 0 ? pair.left : pair.right;
        for (int c = 0; c < 3; ++c) image.at(x, y, c) = texture.at(u, y, c);
        if (view == 0) pair.truth.at(x, y) = on_square ? 12.0f : 4.0f;
      }
  return pair;
}

UnambiguousMatchingOptions DotOptions() {
  UnambiguousMatchingOptions options;
  options.cost.min_disparity = 0;
  options.cost.max_disparity = 19;
  return options;
}

TEST(UnambiguousMatchingTest, RandomDotStereogramIsDenseAndAccurate) {
  const RandomDotPair pair = MakeRandomDots(120, 60);
  const StereoResult result = MatchUnambiguous(pair.left, pair.right, DotOptions());
  const DisparityMetrics m = EvaluateDisparity(result.left_disparity_px, pair.truth, 19);
  EXPECT_GE(m.density(), 0.85) << m.density();
  EXPECT_LE(m.error(), 0.01) << m.error();
  ASSERT_EQ(result.stages.size(), 3u);
  for (std::size_t i = 1; i < result.stages.size(); ++i)
    EXPECT_GE(result.stages[i].matches, result.stages[i - 1].matches);  // only added
}

TEST(UnambiguousMatchingTest, EveryMatchIsStronglyConsistent) {
  const RandomDotPair pair = MakeRandomDots(100, 40);
  UnambiguousMatchingOptions options = DotOptions();
  options.close_slant_gaps = false;  // closed gaps lie within one of consistent matches only
  const StereoResult result = MatchUnambiguous(pair.left, pair.right, options);
  int matches = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 100; ++x) {
      const float d = result.left_disparity_px.at(x, y);
      if (!std::isfinite(d)) continue;
      ++matches;
      const int q = x - int(d);
      ASSERT_GE(q, 0);
      EXPECT_EQ(result.right_disparity_px.at(q, y), d) << x << "," << y;
    }
  EXPECT_GT(matches, 1000);
}

TEST(UnambiguousMatchingTest, DenseModeFillsEveryPixelAccurately) {
  const RandomDotPair pair = MakeRandomDots(120, 60);
  DenseMatchingOptions options;
  options.unambiguous = DotOptions();
  const StereoResult result = MatchDense(pair.left, pair.right, options);
  const DisparityMetrics m = EvaluateDisparity(result.left_disparity_px, pair.truth, 19);
  EXPECT_EQ(m.density(), 1.0);
  EXPECT_LE(m.bad1_rate(), 0.03) << m.bad1_rate();
}

TEST(UnambiguousMatchingTest, RejectsBadOptions) {
  const RandomDotPair pair = MakeRandomDots(40, 8);
  UnambiguousMatchingOptions options = DotOptions();
  options.schedule.discontinuity_costs.clear();
  EXPECT_THROW(MatchUnambiguous(pair.left, pair.right, options), InputError);
  options = DotOptions();
  options.schedule.discontinuity_costs = {0, -1};
  EXPECT_THROW(MatchUnambiguous(pair.left, pair.right, options), InputError);
  options = DotOptions();
  options.cost.max_disparity = 40;
  EXPECT_THROW(MatchUnambiguous(pair.left, pair.right, options), InputError);
}

}  // namespace
}  // namespace rayset::stereo
