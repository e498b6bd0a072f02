#include "rayset/stereo/pixel_lanes_search.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace rayset::stereo {
namespace {

namespace stdx = std::experimental;

// 32 × 32 codes as vectors of the GCC/clang vector extension, whose two-source shuffles
// compile to the target's best permutes (one instruction each with AVX-512) and to correct code
// on any other.
constexpr int kTile = 32;
using TileRow = std::uint16_t __attribute__((vector_size(2 * kTile)));

// Transposes rows r[0 .. 31] in place: five perfect shuffles, each interleaving the first and
// second halves of rows i and i + 16 into rows 2 i and 2 i + 1, move bit s of the column index
// into the row index, so that after all five row and column have traded places.
// (__builtin_shufflevector: GCC 12 and clang both have it; GCC's __builtin_shuffle clang lacks.)
void TransposeTile(TileRow* r) {
  TileRow shuffled[kTile];
  for (int stage = 0; stage < 5; ++stage) {
    for (int i = 0; i < kTile / 2; ++i) {
      const TileRow a = r[i], b = r[i + kTile / 2];
      shuffled[2 * i] =
          __builtin_shufflevector(a, b, 0, 32, 1, 33, 2, 34, 3, 35, 4, 36, 5, 37, 6, 38, 7, 39, 8,
                                  40, 9, 41, 10, 42, 11, 43, 12, 44, 13, 45, 14, 46, 15, 47);
      shuffled[2 * i + 1] = __builtin_shufflevector(a, b, 16, 48, 17, 49, 18, 50, 19, 51, 20, 52,
                                                    21, 53, 22, 54, 23, 55, 24, 56, 25, 57, 26, 58,
                                                    27, 59, 28, 60, 29, 61, 30, 62, 31, 63);
    }
    std::copy(shuffled, shuffled + kTile, r);
  }
}

// The cost of a code, rounded to a float before a margin subtracts it, as the other searches
// round it: out of line, so that the compiler cannot fuse the product into the subtraction.
[[gnu::noinline]] float Decode(std::uint16_t code, float cost_per_code) {
  return float(code) * cost_per_code;
}

}  // namespace

void TransposeCodes(const std::uint16_t* codes, int width, int num_d, std::size_t pitch,
                    std::uint16_t* out) {
  const int tiled_x = width / kTile * kTile, tiled_k = num_d / kTile * kTile;
  TileRow tile[kTile];
  for (int x0 = 0; x0 < tiled_x; x0 += kTile)
    for (int k0 = 0; k0 < tiled_k; k0 += kTile) {
      for (int i = 0; i < kTile; ++i)
        std::memcpy(&tile[i], codes + std::size_t(x0 + i) * num_d + k0, sizeof(TileRow));
      TransposeTile(tile);
      for (int i = 0; i < kTile; ++i)
        std::memcpy(out + std::size_t(k0 + i) * pitch + x0, &tile[i], sizeof(TileRow));
    }
  // The cells outside the tiles, one by one.
  for (int x = 0; x < width; ++x)
    for (int k = x < tiled_x ? tiled_k : 0; k < num_d; ++k)
      out[std::size_t(k) * pitch + x] = codes[std::size_t(x) * num_d + k];
}

void FindBestTwoCodesByPixel(const std::uint16_t* transposed, std::size_t pitch, int offset,
                             int slope, int begin, int end, int num_d, int tolerance,
                             float cost_per_code, DisparityIndex* best, float* margin,
                             float* runner_up) {
  constexpr int kLanes = int(PixelLanes::size());
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const auto cells = [&](int p0, int k) {
    return PixelLanes(transposed + std::size_t(k) * pitch + p0 + offset + slope * k,
                      stdx::element_aligned);
  };
  for (int p0 = begin; p0 < end; p0 += kLanes) {
    // The smallest code and its first index: ties keep the earlier k.
    PixelLanes lowest = cells(p0, 0), index = 0;
    for (int k = 1; k < num_d; ++k) {
      const PixelLanes value = cells(p0, k);
      const auto lower = value < lowest;
      stdx::where(lower, lowest) = value;
      stdx::where(lower, index) = std::uint16_t(k);
    }
    // The smallest code more than `tolerance` from it.
    PixelLanes second = std::numeric_limits<std::uint16_t>::max();
    const PixelLanes t(static_cast<std::uint16_t>(tolerance));
    for (int k = 0; k < num_d; ++k) {
      const PixelLanes at(static_cast<std::uint16_t>(k));
      const auto outside = index > at + t || at > index + t;
      stdx::where(outside, second) = stdx::min(second, cells(p0, k));
    }
    for (int lane = 0; lane < kLanes; ++lane) {
      const int p = p0 + lane, m = index[lane];
      const float cost = Decode(lowest[lane], cost_per_code);
      // Every index within the tolerance of m: no runner-up.
      const bool none = m - tolerance <= 0 && m + tolerance >= num_d - 1;
      runner_up[p] = none ? kInf : Decode(second[lane], cost_per_code);
      best[p] = DisparityIndex(m);
      margin[p] = runner_up[p] - cost;
    }
  }
}

}  // namespace rayset::stereo
