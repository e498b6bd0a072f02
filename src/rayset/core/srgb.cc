#include "rayset/core/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rayset {
namespace {

// The linear values of the decision boundaries c + ½ between codes c and c + 1, in double, so
// that a float is compared with the boundary itself rather than with its rounding.
struct SrgbBoundaries {
  SrgbBoundaries() {
    for (int c = 0; c < 255; ++c) {
      const double s = (c + 0.5) / 255.0;
      linear[c] = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    }
  }
  std::array<double, 255> linear;
};

}  // namespace

std::uint8_t LinearToSrgb8(float linear) {
  static const SrgbBoundaries boundaries;
  if (std::isnan(linear)) return 255;
  // The number of boundaries at or below the value (a binary search, 8 steps).
  return std::uint8_t(
      std::upper_bound(boundaries.linear.begin(), boundaries.linear.end(), double(linear)) -
      boundaries.linear.begin());
}

}  // namespace rayset
