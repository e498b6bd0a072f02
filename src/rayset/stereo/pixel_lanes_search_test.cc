#include "rayset/stereo/pixel_lanes_search.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace rayset::stereo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// a − b of two rounded floats: out of line, so that no product is fused into the subtraction.
[[gnu::noinline]] float Difference(float a, float b) { return a - b; }

TEST(PixelLanesSearchTest, TransposeCodesPutsCellKOfPixelXInRowK) {
  std::mt19937 rng(3);
  // Widths and ranges below, at and beyond whole 32 × 32 tiles.
  for (const auto& [width, num_d] : {std::pair{70, 40}, std::pair{64, 32}, std::pair{31, 7}}) {
    std::vector<std::uint16_t> codes(std::size_t(width) * num_d);
    for (std::uint16_t& c : codes) c = std::uint16_t(rng());
    const std::size_t pitch = width + 5;
    std::vector<std::uint16_t> out(pitch * num_d, 0);
    TransposeCodes(codes.data(), width, num_d, pitch, out.data());
    for (int x = 0; x < width; ++x)
      for (int k = 0; k < num_d; ++k)
        ASSERT_EQ(out[k * pitch + x], codes[std::size_t(x) * num_d + k]) << x << ", " << k;
  }
}

// Each pixel's smallest code, its first index and the smallest more than `tolerance` from it,
// against the pixel's cells searched one by one, for both views' layouts: codes drawn from a few
// values so that ties are common, the largest code included.
TEST(PixelLanesSearchTest, FindsEachPixelsBestTwoMatchesAsASearchOfItsCells) {
  constexpr int kLanes = int(PixelLanes::size());
  std::mt19937 rng(4);
  const std::uint16_t values[] = {0, 8, 16, 800, 801, 65535};
  const float per_code = 0.05f / 200;
  for (const int num_d : {1, 3, 20, 96})
    for (const int tolerance : {0, 1, 2})
      for (const int slope : {0, 1}) {
        const int offset = slope == 1 ? 3 : 0, pixels = 2 * kLanes;
        const int width = pixels + offset + slope * num_d;
        const std::size_t pitch = width;
        std::vector<std::uint16_t> transposed(pitch * num_d);
        for (std::uint16_t& c : transposed) c = values[rng() % 6];
        std::vector<DisparityIndex> best(pixels);
        std::vector<float> margin(pixels), runner_up(pixels);
        FindBestTwoCodesByPixel(transposed.data(), pitch, offset, slope, 0, pixels, num_d,
                                tolerance, per_code, best.data(), margin.data(), runner_up.data());
        for (int p = 0; p < pixels; ++p) {
          const auto cell = [&](int k) { return transposed[k * pitch + p + offset + slope * k]; };
          int m = 0;
          for (int k = 1; k < num_d; ++k)
            if (cell(k) < cell(m)) m = k;
          float second = kInf;
          for (int k = 0; k < num_d; ++k)
            if (std::abs(k - m) > tolerance) second = std::min(second, float(cell(k)) * per_code);
          SCOPED_TRACE(testing::Message() << "D " << num_d << " tolerance " << tolerance
                                          << " slope " << slope << " pixel " << p);
          EXPECT_EQ(best[p], m);
          EXPECT_EQ(runner_up[p], second);
          EXPECT_EQ(margin[p], Difference(second, float(cell(m)) * per_code));
        }
      }
}

}  // namespace
}  // namespace rayset::stereo
