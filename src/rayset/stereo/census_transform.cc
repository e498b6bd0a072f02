#include "rayset/stereo/census_transform.h"

#include <algorithm>
#include <vector>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::stereo {

namespace {
// Bit of neighbour (i, j) of the window, in the order CensusTransform shifts them in: row-major
// from (−radius_x, −radius_y), the centre left out, the first neighbour in the highest bit.
int NeighbourBit(int i, int j, int radius_x, int radius_y) {
  const int width = 2 * radius_x + 1;
  int index = (j + radius_y) * width + (i + radius_x);
  if (index > radius_y * width + radius_x) --index;  // after the centre
  return CensusBits(radius_x, radius_y) - 1 - index;
}
}  // namespace

std::uint64_t CensusInsideBits(int x, int width, int radius_x, int radius_y) {
  std::uint64_t bits = 0;
  for (int j = -radius_y; j <= radius_y; ++j)
    for (int i = -radius_x; i <= radius_x; ++i) {
      if ((i == 0 && j == 0) || x + i < 0 || x + i >= width) continue;
      bits |= std::uint64_t(1) << NeighbourBit(i, j, radius_x, radius_y);
    }
  return bits;
}

CensusImage CensusTransform(const ImageU8& image, int radius_x, int radius_y) {
  CheckInput(radius_x >= 0 && radius_y >= 0, "census radii {} x {} must be >= 0", radius_x,
             radius_y);
  CheckInput(CensusBits(radius_x, radius_y) <= 64, "a census window of {}x{} has more than 64 bits",
             2 * radius_x + 1, 2 * radius_y + 1);
  const int width = image.width(), height = image.height(), channels = image.channels();
  Image<std::uint16_t> intensity(width, height, 1);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = image.row(y);
    std::uint16_t* out = intensity.row(y);
    for (int x = 0; x < width; ++x) {
      int sum = 0;
      for (int c = 0; c < channels; ++c) sum += in[x * channels + c];
      out[x] = std::uint16_t(sum);
    }
  }
  CensusImage census(width, height, 1);
  ParallelFor(0, height, [&](std::int64_t y) {
    thread_local std::vector<const std::uint16_t*> rows;
    rows.resize(2 * radius_y + 1);
    for (int j = -radius_y; j <= radius_y; ++j)
      rows[j + radius_y] = intensity.row(std::clamp(int(y) + j, 0, height - 1));
    const std::uint16_t* centre_row = intensity.row(int(y));
    std::uint64_t* out = census.row(int(y));
    const auto code_at = [&](int x, auto column) {
      const std::uint16_t centre = centre_row[x];
      std::uint64_t code = 0;
      for (int j = 0; j <= 2 * radius_y; ++j)
        for (int i = -radius_x; i <= radius_x; ++i) {
          if (i == 0 && j == radius_y) continue;
          code = (code << 1) | std::uint64_t(rows[j][column(x + i)] < centre);
        }
      return code;
    };
    const auto clamped = [width](int x) { return std::clamp(x, 0, width - 1); };
    const auto inside = [](int x) { return x; };
    const int interior_begin = std::min(radius_x, width);
    const int interior_end = std::max(interior_begin, width - radius_x);
    for (int x = 0; x < interior_begin; ++x) out[x] = code_at(x, clamped);
    for (int x = interior_begin; x < interior_end; ++x) out[x] = code_at(x, inside);
    for (int x = interior_end; x < width; ++x) out[x] = code_at(x, clamped);
  });
  return census;
}

}  // namespace rayset::stereo
