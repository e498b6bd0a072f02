#include "rayset/core/srgb.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace rayset {
namespace {

// The sRGB curve in long double, rounded to the nearest code: the truth the encoder must meet.
int ExactCode(float linear) {
  const long double v = std::clamp<long double>(linear, 0, 1);
  const long double s = v <= 0.0031308L ? 12.92L * v : 1.055L * std::pow(v, 1 / 2.4L) - 0.055L;
  return int(std::lround(255 * s));
}

TEST(LinearToSrgb8, RoundsTheCurveToTheNearestCode) {
  // A million values spread over [0, 1], and the floats on either side of each code boundary
  // (where a float evaluation of the curve is most likely to round the wrong way).
  for (int n = 0; n <= 1000000; ++n) {
    const float v = float(n) / 1000000;
    ASSERT_EQ(LinearToSrgb8(v), ExactCode(v)) << v;
  }
  for (int c = 0; c < 255; ++c) {
    const long double s = (c + 0.5L) / 255;
    const float boundary =
        float(s <= 0.04045L ? s / 12.92L : std::pow((s + 0.055L) / 1.055L, 2.4L));
    float below = boundary, above = boundary;
    for (int step = 0; step < 4; ++step) {
      below = std::nextafter(below, 0.f);
      above = std::nextafter(above, 1.f);
      EXPECT_EQ(LinearToSrgb8(below), ExactCode(below)) << "code " << c << ", " << below;
      EXPECT_EQ(LinearToSrgb8(above), ExactCode(above)) << "code " << c << ", " << above;
    }
    EXPECT_EQ(LinearToSrgb8(below), c);
    EXPECT_EQ(LinearToSrgb8(above), c + 1);
  }
}

TEST(LinearToSrgb8, ClampsOutOfRangeValues) {
  EXPECT_EQ(LinearToSrgb8(-1), 0);
  EXPECT_EQ(LinearToSrgb8(0), 0);
  EXPECT_EQ(LinearToSrgb8(1), 255);
  EXPECT_EQ(LinearToSrgb8(7), 255);
  EXPECT_EQ(LinearToSrgb8(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(LinearToSrgb8(std::numeric_limits<float>::quiet_NaN()), 255);
  // 18 % grey, the photographer's middle grey, is sRGB 118.
  EXPECT_EQ(LinearToSrgb8(0.18f), 118);
}

}  // namespace
}  // namespace rayset
