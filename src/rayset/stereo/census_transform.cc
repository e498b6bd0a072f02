#include "rayset/stereo/census_transform.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "rayset/core/error.h"

namespace rayset::stereo {

namespace {
// Bit of neighbour (i, j) of the window, in the order CensusTransformRows shifts them in: row-major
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

void CensusTransformRows(const ImageU8& image, int radius_x, int radius_y, int y_begin, int y_end,
                         std::uint64_t* codes) {
  CheckInput(radius_x >= 0 && radius_y >= 0, "census radii {} x {} must be >= 0", radius_x,
             radius_y);
  CheckInput(CensusBits(radius_x, radius_y) <= 64, "a census window of {}x{} has more than 64 bits",
             2 * radius_x + 1, 2 * radius_y + 1);
  const int width = image.width(), height = image.height(), channels = image.channels();
  // The intensity of the rows the window reaches, padded by radius_x replicated columns on
  // either side, so that every neighbour of a row is one shifted load.
  const int padded_width = width + 2 * radius_x;
  const int first = std::max(0, y_begin - radius_y), last = std::min(height, y_end + radius_y);
  thread_local std::vector<std::uint16_t> intensity;
  intensity.resize(std::size_t(padded_width) * std::max(0, last - first));
  for (int y = first; y < last; ++y) {
    const std::uint8_t* in = image.row(y);
    std::uint16_t* out = intensity.data() + std::size_t(y - first) * padded_width + radius_x;
    // The channel count spelled out, so that the sums vectorise.
    if (channels == 3) {
      for (int x = 0; x < width; ++x)
        out[x] = std::uint16_t(in[3 * x] + in[3 * x + 1] + in[3 * x + 2]);
    } else {
      for (int x = 0; x < width; ++x)
        out[x] = std::uint16_t(std::accumulate(in + x * channels, in + (x + 1) * channels, 0));
    }
    std::fill(out - radius_x, out, out[0]);
    std::fill(out + width, out + width + radius_x, out[width - 1]);
  }
  const auto padded_row = [&](int y) {
    return intensity.data() + std::size_t(std::clamp(y, 0, height - 1) - first) * padded_width +
           radius_x;
  };
  const int bits = CensusBits(radius_x, radius_y);
  // The code in 16-bit parts, part p holding bits [16 p, 16 p + 16), built for the whole row one
  // neighbour at a time: 16-bit lanes compare twice as many pixels per instruction as 64-bit
  // codes would.
  thread_local std::vector<std::uint16_t> parts;
  for (int y = y_begin; y < y_end; ++y) {
    parts.assign(std::size_t(4) * width, 0);
    const std::uint16_t* centre = padded_row(y);
    int bit = bits;
    for (int j = -radius_y; j <= radius_y; ++j) {
      const std::uint16_t* row = padded_row(y + j);
      for (int i = -radius_x; i <= radius_x; ++i) {
        if (i == 0 && j == 0) continue;
        --bit;
        std::uint16_t* part = parts.data() + std::size_t(bit / 16) * width;
        const std::uint16_t* neighbour = row + i;
        for (int x = 0; x < width; ++x)
          part[x] = std::uint16_t(part[x] << 1 | int(neighbour[x] < centre[x]));
      }
    }
    std::uint64_t* out = codes + std::size_t(y - y_begin) * width;
    for (int x = 0; x < width; ++x) {
      std::uint64_t code = 0;
      for (int p = 0; p < 4; ++p)
        code |= std::uint64_t(parts[std::size_t(p) * width + x]) << 16 * p;
      out[x] = code;
    }
  }
}

}  // namespace rayset::stereo
