#include "rayset/video/stereo_motion.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset::video {
namespace {

constexpr float kNone = std::numeric_limits<float>::infinity();
constexpr int kWidth = 128, kHeight = 96;
// The scene moves by this many pixels from one step to the next.
constexpr int kDx = 3, kDy = 1;

// Smooth random texture, wide enough for kDx, kDy of motion to stay inside.
cv::Mat Texture() {
  cv::Mat noise(kHeight + 2 * kDy + 2, kWidth + 2 * kDx + 2, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  return noise;
}

// The picture at step `k`: the texture moved by k · (kDx, kDy).
ImageU8 Picture(const cv::Mat& texture, int k) {
  const cv::Rect window(kDx + 1 - k * kDx, kDy + 1 - k * kDy, kWidth, kHeight);
  return FromMat<std::uint8_t>(texture(window).clone());
}

// The true disparity at step `k`: a slanted surface that moves with the texture.
float Truth(int x, int y, int k) {
  return 6 + 0.03f * float(x - k * kDx) + 0.01f * float(y - k * kDy);
}

ImageF TrueMap(int k) {
  ImageF map(kWidth, kHeight, 1);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) map.at(x, y) = Truth(x, y, k);
  return map;
}

TEST(StereoMotion, RemovesWhatTimeContradictsAndAddsWhatItConfirms) {
  const cv::Mat texture = Texture();
  const ImageU8 before = Picture(texture, -1), now = Picture(texture, 0),
                after = Picture(texture, 1);
  const ImageF before_map = TrueMap(-1), after_map = TrueMap(1);

  // This step's matching: most pixels right, some wrong by 4 px, some unassigned with a right
  // or a wrong candidate.
  enum Kind { kRight, kWrong, kRightCandidate, kWrongCandidate };
  ImageF matched(kWidth, kHeight, 1), candidates(kWidth, kHeight, 1, kNone);
  std::vector<Kind> kind(std::size_t(kWidth) * kHeight);
  std::mt19937 random(3);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Kind k = Kind(std::uniform_int_distribution<int>(0, 9)(random) % 4 == 0
                              ? std::uniform_int_distribution<int>(1, 3)(random)
                              : 0);
      kind[std::size_t(y) * kWidth + x] = k;
      matched.at(x, y) = k == kRight ? Truth(x, y, 0) : k == kWrong ? Truth(x, y, 0) + 4 : kNone;
      if (k == kRightCandidate) candidates.at(x, y) = Truth(x, y, 0);
      if (k == kWrongCandidate) candidates.at(x, y) = Truth(x, y, 0) - 4;
    }

  const StereoMotionResult result =
      CheckWithMotion(now, matched, candidates, {{&before, &before_map}, {&after, &after_map}});

  // Scored inside a margin where both neighbours see the pixel.
  int count[4] = {}, given[4] = {}, right[4] = {};
  for (int y = 4; y < kHeight - 4; ++y)
    for (int x = 6; x < kWidth - 6; ++x) {
      const Kind k = kind[std::size_t(y) * kWidth + x];
      const float d = result.disparity_px.at(x, y);
      ++count[k];
      given[k] += std::isfinite(d);
      right[k] += std::abs(d - Truth(x, y, 0)) < 1e-4f;
    }
  EXPECT_GE(right[kRight], 0.98 * count[kRight]);
  EXPECT_LE(given[kWrong], 0.05 * count[kWrong]);
  EXPECT_GE(right[kRightCandidate], 0.90 * count[kRightCandidate]);
  EXPECT_LE(given[kWrongCandidate], 0.05 * count[kWrongCandidate]);
  EXPECT_GT(result.removed, 0);
  EXPECT_GT(result.added, 0);
  EXPECT_GT(result.confirmed, result.kept);
}

TEST(StereoMotion, WithoutNeighboursTheMatchesStand) {
  const cv::Mat texture = Texture();
  const ImageU8 now = Picture(texture, 0);
  ImageF matched = TrueMap(0), candidates(kWidth, kHeight, 1, 3.0f);
  matched.at(5, 5) = kNone;
  const StereoMotionResult result = CheckWithMotion(now, matched, candidates, {});
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      EXPECT_EQ(result.disparity_px.at(x, y), matched.at(x, y)) << x << "," << y;
  EXPECT_EQ(result.removed + result.added + result.confirmed, 0);
}

TEST(StereoMotion, RefusesMapsOfAnotherSize) {
  const ImageU8 now(16, 8, 3);
  EXPECT_THROW(CheckWithMotion(now, ImageF(8, 8, 1), ImageF(16, 8, 1), {}), InputError);
  StereoMotionOptions options;
  options.agreement_px = 0;
  EXPECT_THROW(CheckWithMotion(now, ImageF(16, 8, 1), ImageF(16, 8, 1), {}, options), InputError);
}

}  // namespace
}  // namespace rayset::video
