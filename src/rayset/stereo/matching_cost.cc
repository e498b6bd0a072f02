#include "rayset/stereo/matching_cost.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/stereo/census_transform.h"

namespace rayset::stereo {
namespace {

// One scanline's samples and, for Birchfield–Tomasi, the range spanned by the linear
// interpolation half a pixel either side: [lo, hi] ∋ I(x).
struct ScanlineRange {
  std::vector<float> value, lo, hi;
};

void FillRange(const std::uint8_t* row, int width, int channels, int channel,
               bool sampling_insensitive, ScanlineRange& out) {
  out.value.resize(width);
  out.lo.resize(width);
  out.hi.resize(width);
  for (int x = 0; x < width; ++x) out.value[x] = row[x * channels + channel];
  for (int x = 0; x < width; ++x) {
    const float v = out.value[x];
    if (!sampling_insensitive) {
      out.lo[x] = out.hi[x] = v;
      continue;
    }
    const float minus = 0.5f * (v + out.value[std::max(x - 1, 0)]);
    const float plus = 0.5f * (v + out.value[std::min(x + 1, width - 1)]);
    out.lo[x] = std::min({v, minus, plus});
    out.hi[x] = std::max({v, minus, plus});
  }
}

// Pixel costs of one scanline: the truncated colour dissimilarity averaged over the channels
// and the census term, weighted.
void PixelCostRow(const ImageU8& left, const ImageU8& right, const CensusImage* left_census,
                  const CensusImage* right_census, const std::vector<std::uint64_t>& inside, int y,
                  const MatchingCostOptions& options, std::vector<ScanlineRange>& scratch,
                  float* out) {
  const int width = left.width(), channels = left.channels();
  const int num_d = options.num_disparities();
  const bool bt = options.dissimilarity == Dissimilarity::kBirchfieldTomasi;
  const float truncation_sum = options.truncation * float(channels);
  const float colour_scale = options.colour_weight / float(channels);
  scratch.resize(2 * channels);
  for (int c = 0; c < channels; ++c) {
    FillRange(left.row(y), width, channels, c, bt, scratch[2 * c]);
    FillRange(right.row(y), width, channels, c, bt, scratch[2 * c + 1]);
  }
  std::fill(out, out + std::size_t(width) * num_d, 0.0f);
  for (int c = 0; c < channels; ++c) {
    const ScanlineRange& l = scratch[2 * c];
    const ScanlineRange& r = scratch[2 * c + 1];
    for (int x = 0; x < width; ++x) {
      float* cell = out + std::size_t(x) * num_d;
      const float lv = l.value[x], llo = l.lo[x], lhi = l.hi[x];
      // Right pixel xr = x − min_disparity − k; k beyond k_end has xr < 0.
      const int k_end = std::clamp(x - options.min_disparity + 1, 0, num_d);
      const int k_begin = std::clamp(x - options.min_disparity - (width - 1), 0, k_end);
      for (int k = k_begin; k < k_end; ++k) {
        const int xr = x - options.min_disparity - k;
        const float rv = r.value[xr];
        // Birchfield–Tomasi: the smaller of the two one-sided distances.
        const float left_to_right = std::max({0.0f, lv - r.hi[xr], r.lo[xr] - lv});
        const float right_to_left = std::max({0.0f, rv - lhi, llo - rv});
        cell[k] += std::min(left_to_right, right_to_left);
      }
    }
  }
  const std::uint64_t* left_codes = left_census ? left_census->row(y) : nullptr;
  const std::uint64_t* right_codes = right_census ? right_census->row(y) : nullptr;
  const float outside = options.max_pixel_cost();

  for (int x = 0; x < width; ++x) {
    float* cell = out + std::size_t(x) * num_d;
    const int k_end = std::clamp(x - options.min_disparity + 1, 0, num_d);
    const int k_begin = std::clamp(x - options.min_disparity - (width - 1), 0, k_end);
    std::fill(cell, cell + k_begin, outside);
    std::fill(cell + k_end, cell + num_d, outside);
    for (int k = k_begin; k < k_end; ++k) {
      cell[k] = colour_scale * std::min(cell[k], truncation_sum);
      if (left_codes != nullptr) {
        const int xr = x - options.min_disparity - k;
        const std::uint64_t differ = (left_codes[x] ^ right_codes[xr]) & inside[x] & inside[xr];
        cell[k] += options.census_weight * float(std::popcount(differ));
      }
    }
  }
}

}  // namespace

float MatchingCostOptions::max_pixel_cost() const {
  const float census = census_weight > 0
                           ? census_weight * float(CensusBits(census_radius_x, census_radius_y))
                           : 0.0f;
  return colour_weight * truncation + census;
}

void MatchingCostOptions::Check(int image_width) const {
  CheckInput(min_disparity >= 0, "minimum disparity {} must be >= 0", min_disparity);
  CheckInput(min_disparity < max_disparity,
             "minimum disparity {} must be smaller than the maximum disparity {}", min_disparity,
             max_disparity);
  CheckInput(max_disparity < image_width,
             "maximum disparity {} must be smaller than the image width {}", max_disparity,
             image_width);
  CheckInput(num_disparities() <= 32767, "disparity range of {} values is too wide (max 32767)",
             num_disparities());
  CheckInput(truncation > 0, "truncation {} must be positive", truncation);
  CheckInput(window_radius >= 0, "window radius {} must be >= 0", window_radius);
  CheckInput(colour_weight >= 0 && census_weight >= 0,
             "cost weights (colour {}, census {}) must be >= 0", colour_weight, census_weight);
  CheckInput(colour_weight > 0 || census_weight > 0,
             "the colour and census weights are both 0: the cost would be 0 everywhere");
  CheckInput(census_radius_x >= 0 && census_radius_y >= 0 &&
                 CensusBits(census_radius_x, census_radius_y) <= 64,
             "a census window of {}x{} is not possible (at most 64 neighbours)",
             2 * census_radius_x + 1, 2 * census_radius_y + 1);
}

CostVolume ComputeMatchingCost(const ImageU8& left, const ImageU8& right,
                               const MatchingCostOptions& options) {
  CheckInput(!left.empty() && !right.empty(), "stereo images must not be empty");
  CheckInput(left.width() == right.width() && left.height() == right.height(),
             "left image is {}x{} but right image is {}x{}", left.width(), left.height(),
             right.width(), right.height());
  CheckInput(left.channels() == right.channels() && (left.channels() == 1 || left.channels() == 3),
             "stereo images must both have 1 or 3 channels (got {} and {})", left.channels(),
             right.channels());
  options.Check(left.width());

  const int width = left.width(), height = left.height(), num_d = options.num_disparities();
  const int r = options.window_radius;
  CostVolume volume(width, height, options.min_disparity, num_d);
  const bool census = options.census_weight > 0;
  CensusImage left_census, right_census;
  if (census) {
    left_census = CensusTransform(left, options.census_radius_x, options.census_radius_y);
    right_census = CensusTransform(right, options.census_radius_x, options.census_radius_y);
  }
  const CensusImage* left_codes = census ? &left_census : nullptr;
  const CensusImage* right_codes = census ? &right_census : nullptr;
  std::vector<std::uint64_t> inside(census ? width : 0);  // census bits inside, per column
  for (std::size_t x = 0; x < inside.size(); ++x)
    inside[x] = CensusInsideBits(int(x), width, options.census_radius_x, options.census_radius_y);
  const std::size_t row_size = volume.row_size();

  // Pass 1, per scanline: pixel costs summed over a horizontal window (borders
  // replicated). Every sum is over a fixed sequence of terms, so the result does not depend on
  // the number of threads.
  ParallelFor(0, height, [&](std::int64_t y) {
    thread_local std::vector<ScanlineRange> scratch;
    thread_local std::vector<float> raw;
    if (r == 0) {
      PixelCostRow(left, right, left_codes, right_codes, inside, int(y), options, scratch,
                   volume.row(int(y)));
      return;
    }
    raw.resize(row_size);
    PixelCostRow(left, right, left_codes, right_codes, inside, int(y), options, scratch,
                 raw.data());
    float* out = volume.row(int(y));
    for (int x = 0; x < width; ++x) {
      float* o = out + std::size_t(x) * num_d;
      std::fill(o, o + num_d, 0.0f);
      for (int j = -r; j <= r; ++j) {
        const float* in = raw.data() + std::size_t(std::clamp(x + j, 0, width - 1)) * num_d;
        for (int k = 0; k < num_d; ++k) o[k] += in[k];
      }
    }
  });

  // Pass 2, per strip of columns: the vertical window, keeping the rows it still needs in a ring
  // because the volume is overwritten in place.
  const float scale = 1.0f / float((2 * r + 1) * (2 * r + 1));
  const std::size_t strip = 4096;
  const std::int64_t num_strips = std::int64_t((row_size + strip - 1) / strip);
  ParallelFor(0, num_strips, [&](std::int64_t s) {
    const std::size_t begin = std::size_t(s) * strip;
    const std::size_t n = std::min(strip, row_size - begin);
    const int ring_rows = 2 * r + 1;
    thread_local std::vector<float> ring;
    ring.resize(std::size_t(ring_rows) * n);
    int loaded = -1;  // last row copied into the ring
    for (int y = 0; y < height; ++y) {
      for (; loaded < std::min(height - 1, y + r); ++loaded) {
        const float* src = volume.row(loaded + 1) + begin;
        std::copy(src, src + n, ring.data() + std::size_t((loaded + 1) % ring_rows) * n);
      }
      float* out = volume.row(y) + begin;
      std::fill(out, out + n, 0.0f);
      for (int j = -r; j <= r; ++j) {
        const float* in =
            ring.data() + std::size_t(std::clamp(y + j, 0, height - 1) % ring_rows) * n;
        for (std::size_t i = 0; i < n; ++i) out[i] += in[i];
      }
      for (std::size_t i = 0; i < n; ++i) out[i] *= scale;
    }
  });
  return volume;
}

}  // namespace rayset::stereo
