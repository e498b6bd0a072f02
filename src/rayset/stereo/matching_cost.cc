#include "rayset/stereo/matching_cost.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <experimental/simd>
#include <optional>
#include <type_traits>
#include <vector>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/stereo/census_transform.h"

namespace rayset::stereo {
namespace {

namespace stdx = std::experimental;
using FloatV = stdx::native_simd<float>;
using Int16V = stdx::native_simd<std::int16_t>;
using Uint16V = stdx::native_simd<std::uint16_t>;
constexpr int kLanes = int(FloatV::size());
constexpr int kInt16Lanes = int(Int16V::size());

// cost + weight · differing bits, rounded as GCC has always compiled it: fused into one FMA
// where the target has one, else two roundings. The stereo defaults were tuned on these values.
float AddCensus(float cost, float weight, int differing) {
#ifdef __FP_FAST_FMAF
  return std::fma(weight, float(differing), cost);
#else
  return cost + weight * float(differing);
#endif
}

// One scanline's samples of one channel and, for Birchfield–Tomasi, the range spanned by the
// linear interpolation half a pixel either side: [lo, hi] ∋ I(x). All three doubled, so that
// they and the dissimilarities are integers; 16-bit lanes compute twice as many as floats.
void FillRange(const std::uint8_t* row, int width, int channels, int channel,
               bool sampling_insensitive, std::int16_t* value, std::int16_t* lo, std::int16_t* hi) {
  const auto fill = [&](int x, int v, int left, int right) {
    value[x] = std::int16_t(2 * v);
    const int minus = sampling_insensitive ? v + left : 2 * v;
    const int plus = sampling_insensitive ? v + right : 2 * v;
    lo[x] = std::int16_t(std::min({2 * v, minus, plus}));
    hi[x] = std::int16_t(std::max({2 * v, minus, plus}));
  };
  const std::uint8_t* in = row + channel;
  const auto at = [&](int x) { return int(in[std::clamp(x, 0, width - 1) * channels]); };
  fill(0, at(0), at(-1), at(1));
  // Inside the row no neighbour needs clamping, and the loop vectorises.
  for (int x = 1; x < width - 1; ++x)
    fill(x, in[x * channels], in[(x - 1) * channels], in[(x + 1) * channels]);
  if (width > 1) fill(width - 1, at(width - 1), at(width - 2), at(width));
}

// Where SumRows puts its sums: floats times a scale, 16-bit codes rounded to the nearest code,
// or integer sums times a whole number of codes (ForEachQuantizedCostRow), written as they are
// summed rather than in a second pass.
struct FloatSums {
  float* out;
  float scale = 1;
  using Cell = float;
  void Store(std::size_t i, const FloatV& sums) const {
    (sums * scale).copy_to(out + i, stdx::element_aligned);
  }
  void Store(std::size_t i, const FloatV& sums, std::size_t count) const {
    const FloatV scaled = sums * scale;
    for (std::size_t l = 0; l < count; ++l) out[i + l] = scaled[l];
  }
};
struct CodeSums {
  std::uint16_t* out;
  float scale, codes_per_cost;
  using Cell = float;
  stdx::rebind_simd_t<std::uint16_t, FloatV> Codes(const FloatV& sums) const {
    return stdx::static_simd_cast<stdx::rebind_simd_t<std::uint16_t, FloatV>>(
        stdx::min((sums * scale) * codes_per_cost + 0.5f, FloatV(65535.0f)));
  }
  void Store(std::size_t i, const FloatV& sums) const {
    Codes(sums).copy_to(out + i, stdx::element_aligned);
  }
  void Store(std::size_t i, const FloatV& sums, std::size_t count) const {
    const auto codes = Codes(sums);
    for (std::size_t l = 0; l < count; ++l) out[i + l] = codes[l];
  }
};
struct IntegerSums {
  std::uint16_t* out;
  std::uint16_t codes_per_unit;
  using Cell = std::uint16_t;
  void Store(std::size_t i, const Uint16V& sums) const {
    (sums * codes_per_unit).copy_to(out + i, stdx::element_aligned);
  }
  void Store(std::size_t i, const Uint16V& sums, std::size_t count) const {
    for (std::size_t l = 0; l < count; ++l) out[i + l] = std::uint16_t(sums[l] * codes_per_unit);
  }
};

// Sums ((0 + in[0][i]) + in[1][i]) + … for i < n into `sums`: the terms of every sum in a fixed
// order, so that float results do not depend on how the volume is cut up. The inputs are read a
// vector at a time, up to a vector's lanes − 1 cells past n.
template <typename Sums>
void SumRows(const typename Sums::Cell* const* in, int count, std::size_t n, const Sums& sums) {
  using V = stdx::native_simd<typename Sums::Cell>;
  constexpr std::size_t lanes = V::size();
  const auto load = [](const auto* p) { return V(p, stdx::element_aligned); };
  const auto sum = [&](std::size_t i) {
    V s = 0;
    for (int j = 0; j < count; ++j) s += load(in[j] + i);
    return s;
  };
  std::size_t i = 0;
  // Four vectors at a time: four independent chains of adds hide their latency.
  for (; i + 4 * lanes <= n; i += 4 * lanes) {
    V s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (int j = 0; j < count; ++j) {
      const auto* row = in[j] + i;
      s0 += load(row);
      s1 += load(row + lanes);
      s2 += load(row + 2 * lanes);
      s3 += load(row + 3 * lanes);
    }
    sums.Store(i, s0);
    sums.Store(i + lanes, s1);
    sums.Store(i + 2 * lanes, s2);
    sums.Store(i + 3 * lanes, s3);
  }
  for (; i + lanes <= n; i += lanes) sums.Store(i, sum(i));
  if (i < n) sums.Store(i, sum(i), n - i);
}

// Pixel costs as integers, cost = unit · (colour · min(S, truncation) + census · bits) with S the
// doubled dissimilarity summed over the channels: where the two weights are small whole
// multiples of one unit (the defaults: 0.05, 1 and 4) and the box sum of the largest pixel cost
// fits 16 bits. Integer sums are exact in any order and take half the bytes and lanes of floats.
struct IntegerCosts {
  float unit = 0;
  int colour = 0, census = 0, truncation = 0;
  int largest = 0;  // of a pixel
};
std::optional<IntegerCosts> FindIntegerCosts(const MatchingCostOptions& options, int channels) {
  // Per unit of S: colour_weight / channels / 2; truncation in units of S: 2 · truncation ·
  // channels.
  const double colour = options.colour_weight / channels / 2.0, census = options.census_weight;
  const double truncation = 2.0 * options.truncation * channels;
  const auto whole = [](double v) {
    return std::abs(v - std::round(v)) <= 1e-6 * std::max(1.0, v);
  };
  if (!whole(truncation)) return std::nullopt;
  const int bits =
      options.census_weight > 0 ? CensusBits(options.census_radius_x, options.census_radius_y) : 0;
  const int box = (2 * options.window_radius + 1) * (2 * options.window_radius + 1);
  for (int colour_units = colour > 0 ? 1 : 0; colour_units <= 64; ++colour_units) {
    const double unit = colour > 0 ? colour / colour_units : census;
    const double census_units = census / unit;
    if (!whole(census_units) || census_units > 64) continue;
    IntegerCosts costs{float(unit), colour_units, int(std::round(census_units)),
                       int(std::round(truncation)), 0};
    costs.largest = costs.colour * costs.truncation + costs.census * bits;
    if (costs.largest == 0 || double(costs.largest) * box > 65535) return std::nullopt;
    return costs;
  }
  return std::nullopt;
}

// A chunk's census codes (CensusTransformRows): rows first, first + 1, … of width codes each;
// no codes: no census term.
struct CensusRows {
  const std::uint64_t* codes = nullptr;
  int first = 0, width = 0;
  const std::uint64_t* row(int y) const { return codes + std::size_t(y - first) * width; }
};

// Pixel costs of scanlines, summed over the horizontal window (borders replicated): the
// truncated colour dissimilarity summed over the channels and the census term, weighted. The
// right scanline is kept reversed, so that the right pixels x − min_disparity − k of left pixel
// x are contiguous in k and a pixel's costs are computed a vector of disparities at a time. The
// pixel costs live in a ring of the window's 2 r + 1 cells, which stays in the L1 cache.
template <typename Cell>
class WindowSums {
 public:
  // `integer`: the pixel costs as integers (Cell = std::uint16_t), else floats.
  WindowSums(const ImageU8& left, const ImageU8& right, CensusRows left_census,
             CensusRows right_census, const MatchingCostOptions& options,
             const IntegerCosts* integer);

  // Row y's sums into out: W cells of D costs, followed by a vector of scratch.
  void SumRow(int y, Cell* out);

 private:
  static constexpr int kCellLanes = int(stdx::native_simd<Cell>::size());
  // Pixel x's costs into cell[0, D).
  void PixelCosts(int x, Cell* cell);

  const ImageU8& left_;
  const ImageU8& right_;
  const CensusRows left_census_, right_census_;
  const MatchingCostOptions& options_;
  const IntegerCosts* integer_;
  const int width_, channels_, num_d_, radius_;
  const float truncation_sum_, colour_scale_;
  const Cell outside_;
  // Reversed index W − 1 − x_right of every right pixel a vector of left pixel x reads.
  const std::size_t padded_;
  const std::size_t cell_stride_;  // D rounded up to whole vectors

  std::vector<std::uint64_t> inside_, right_inside_;  // census bits inside the image, per column
  // Per channel: value, lo and hi of the left scanline, then of the reversed right one.
  std::vector<std::int16_t> left_ranges_, right_ranges_;
  std::vector<std::int16_t> colour_;           // dissimilarity summed over the channels, per k
  const std::uint64_t* left_codes_ = nullptr;  // of the row being summed
  std::vector<std::uint64_t> right_codes_;     // reversed
  std::vector<Cell> cells_;                    // ring of pixel costs
  std::vector<const Cell*> window_;
};

template <typename Cell>
WindowSums<Cell>::WindowSums(const ImageU8& left, const ImageU8& right, CensusRows left_census,
                             CensusRows right_census, const MatchingCostOptions& options,
                             const IntegerCosts* integer)
    : left_(left),
      right_(right),
      left_census_(left_census),
      right_census_(right_census),
      options_(options),
      integer_(integer),
      width_(left.width()),
      channels_(left.channels()),
      num_d_(options.num_disparities()),
      radius_(options.window_radius),
      truncation_sum_(options.truncation * float(channels_)),
      colour_scale_(options.colour_weight / float(channels_)),
      outside_(integer != nullptr ? Cell(integer->largest) : Cell(options.max_pixel_cost())),
      padded_(std::size_t(width_ + options.min_disparity + num_d_ + kInt16Lanes)),
      cell_stride_(std::size_t(num_d_ + kCellLanes - 1) / kCellLanes * kCellLanes),
      left_ranges_(3 * channels_ * std::size_t(width_)),
      right_ranges_(3 * channels_ * padded_),
      colour_(num_d_ + kInt16Lanes),
      cells_((2 * radius_ + 1) * cell_stride_),
      window_(2 * radius_ + 1) {
  if (left_census.codes == nullptr) return;
  inside_.resize(width_);
  for (int x = 0; x < width_; ++x)
    inside_[x] = CensusInsideBits(x, width_, options.census_radius_x, options.census_radius_y);
  right_inside_.assign(inside_.rbegin(), inside_.rend());
  right_codes_.resize(width_);
}

template <typename Cell>
void WindowSums<Cell>::SumRow(int y, Cell* out) {
  const bool bt = options_.dissimilarity == Dissimilarity::kBirchfieldTomasi;
  const std::size_t w = std::size_t(width_);
  for (int c = 0; c < channels_; ++c) {
    std::int16_t* l = left_ranges_.data() + 3 * c * w;
    FillRange(left_.row(y), width_, channels_, c, bt, l, l + w, l + 2 * w);
    std::int16_t* r = right_ranges_.data() + 3 * c * padded_;
    FillRange(right_.row(y), width_, channels_, c, bt, r, r + padded_, r + 2 * padded_);
    for (int i = 0; i < 3; ++i) std::reverse(r + i * padded_, r + i * padded_ + w);
  }
  if (left_census_.codes != nullptr) {
    left_codes_ = left_census_.row(y);
    std::reverse_copy(right_census_.row(y), right_census_.row(y) + w, right_codes_.begin());
  }

  const int ring = 2 * radius_ + 1;
  const auto cell = [&](int x) { return cells_.data() + std::size_t(x % ring) * cell_stride_; };
  int summed = 0;  // next pixel whose window to sum
  for (int x = 0; x < width_; ++x) {
    PixelCosts(x, cell(x));
    // Pixel x completes the window of x − r; the last one completes all remaining windows.
    for (const int last = x + 1 < width_ ? x - radius_ : x; summed <= last; ++summed) {
      for (int j = -radius_; j <= radius_; ++j)
        window_[j + radius_] = cell(std::clamp(summed + j, 0, width_ - 1));
      // Whole vectors: the spill into the next cell is overwritten by its own sums.
      Cell* sums = out + std::size_t(summed) * num_d_;
      if constexpr (std::is_same_v<Cell, float>)
        SumRows(window_.data(), ring, cell_stride_, FloatSums{sums});
      else
        SumRows(window_.data(), ring, cell_stride_, IntegerSums{sums, 1});
    }
  }
}

template <typename Cell>
void WindowSums<Cell>::PixelCosts(int x, Cell* cell) {
  const std::size_t w = std::size_t(width_);
  const int min_d = options_.min_disparity;
  // Right pixel x − min_d − k at reversed index base + k; k from k_end on has x_right < 0.
  const std::size_t base = std::size_t(width_ - 1 - x + min_d);
  const int k_end = std::clamp(x - min_d + 1, 0, num_d_);
  std::int16_t* colour = colour_.data();
  for (int k = 0; k < k_end; k += kInt16Lanes) {
    Int16V sum = 0;
    for (int c = 0; c < channels_; ++c) {
      const std::int16_t* l = left_ranges_.data() + 3 * c * w + x;
      const Int16V lv = l[0], llo = l[w], lhi = l[2 * w];
      const std::int16_t* r = right_ranges_.data() + 3 * c * padded_ + base + k;
      const Int16V rv(r, stdx::element_aligned), rlo(r + padded_, stdx::element_aligned),
          rhi(r + 2 * padded_, stdx::element_aligned);
      // Birchfield–Tomasi: the smaller of the two one-sided distances.
      const Int16V left_to_right = stdx::max(stdx::max(Int16V(0), lv - rhi), rlo - lv);
      const Int16V right_to_left = stdx::max(stdx::max(Int16V(0), rv - lhi), llo - rv);
      sum += stdx::min(left_to_right, right_to_left);
    }
    sum.copy_to(colour + k, stdx::element_aligned);
  }
  // A cell from the dissimilarity summed over the channels and the census bits that differ (0
  // adds nothing in either form).
  const auto combine = [&](int k, int differing) {
    if constexpr (std::is_same_v<Cell, std::uint16_t>) {
      return Cell(integer_->colour * std::min(int(colour[k]), integer_->truncation) +
                  integer_->census * differing);
    } else {
      // Halved back, a sum is exactly the float sum of the channels' dissimilarities it replaces.
      const float colour_cost = colour_scale_ * std::min(0.5f * float(colour[k]), truncation_sum_);
      return AddCensus(colour_cost, options_.census_weight, differing);
    }
  };
  if (left_codes_ != nullptr) {
    const std::uint64_t code = left_codes_[x], inside = inside_[x];
    const std::uint64_t* right_codes = right_codes_.data() + base;
    const std::uint64_t* right_inside = right_inside_.data() + base;
    for (int k = 0; k < k_end; ++k)
      cell[k] = combine(k, std::popcount((code ^ right_codes[k]) & inside & right_inside[k]));
  } else {
    for (int k = 0; k < k_end; ++k) cell[k] = combine(k, 0);
  }
  std::fill(cell + k_end, cell + num_d_, outside_);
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

namespace {

void CheckPair(const ImageU8& left, const ImageU8& right, const MatchingCostOptions& options) {
  CheckInput(!left.empty() && !right.empty(), "stereo images must not be empty");
  CheckInput(left.width() == right.width() && left.height() == right.height(),
             "left image is {}x{} but right image is {}x{}", left.width(), left.height(),
             right.width(), right.height());
  CheckInput(left.channels() == right.channels() && (left.channels() == 1 || left.channels() == 3),
             "stereo images must both have 1 or 3 channels (got {} and {})", left.channels(),
             right.channels());
  options.Check(left.width());
}

// The costs of a checked pair, row by row, as floats or (given `integer`) integers:
// write_row(y, sum_into) receives a function that writes row y's box sums (width × D of them) to
// the FloatSums, CodeSums or IntegerSums it is given.
template <typename Cell, typename WriteRow>
void ComputeCosts(const ImageU8& left, const ImageU8& right, const MatchingCostOptions& options,
                  const IntegerCosts* integer, const WriteRow& write_row) {
  const int width = left.width(), height = left.height(), num_d = options.num_disparities();
  const int r = options.window_radius;
  const bool census = options.census_weight > 0;
  const std::size_t row_size = std::size_t(width) * num_d;
  const std::size_t padded_row_size = row_size + stdx::native_simd<Cell>::size();

  // Each chunk of output rows keeps the horizontal sums of the rows its vertical window still
  // needs in a ring, so that the volume is written once. A chunk recomputes the 2 r rows it
  // shares with its neighbours; four chunks per thread keep both that and the imbalance small.
  const int ring_rows = 2 * r + 1;
  const int chunk_rows = std::max(1, (height + 4 * NumThreads() - 1) / (4 * NumThreads()));
  ParallelFor(0, (height + chunk_rows - 1) / chunk_rows, [&](std::int64_t chunk) {
    thread_local std::vector<Cell> ring;
    ring.resize(ring_rows * padded_row_size);
    std::vector<const Cell*> window(ring_rows);
    const int begin = int(chunk) * chunk_rows, end = std::min(height, begin + chunk_rows);
    // The census codes of the rows the chunk's windows reach, computed here rather than for the
    // whole image: a volume's worth of codes allocated and freed per pair made the allocator
    // hand pages back to the kernel, and fresh pages cost more than the work.
    thread_local std::vector<std::uint64_t> left_codes, right_codes;
    CensusRows left_census, right_census;
    if (census) {
      const int first = std::max(0, begin - r), last = std::min(height, end + r);
      const auto transform = [&](const ImageU8& image, std::vector<std::uint64_t>& codes) {
        codes.resize(std::size_t(width) * (last - first));
        CensusTransformRows(image, options.census_radius_x, options.census_radius_y, first, last,
                            codes.data());
        return CensusRows{codes.data(), first, width};
      };
      left_census = transform(left, left_codes);
      right_census = transform(right, right_codes);
    }
    WindowSums<Cell> sums(left, right, left_census, right_census, options, integer);
    const auto ring_row = [&](int y) { return ring.data() + (y % ring_rows) * padded_row_size; };
    for (int y = begin, next = std::max(0, begin - r); y < end; ++y) {
      for (; next <= std::min(height - 1, y + r); ++next) sums.SumRow(next, ring_row(next));
      for (int j = -r; j <= r; ++j) window[j + r] = ring_row(std::clamp(y + j, 0, height - 1));
      write_row(y, [&](const auto& sums) { SumRows(window.data(), ring_rows, row_size, sums); });
    }
  });
}

// The box average's factor.
float BoxScale(const MatchingCostOptions& options) {
  const int side = 2 * options.window_radius + 1;
  return 1.0f / float(side * side);
}

}  // namespace

CostVolume ComputeMatchingCost(const ImageU8& left, const ImageU8& right,
                               const MatchingCostOptions& options) {
  CheckPair(left, right, options);
  CostVolume volume(left.width(), left.height(), options.min_disparity, options.num_disparities());
  const float scale = BoxScale(options);
  ComputeCosts<float>(left, right, options, nullptr, [&](int y, const auto& sum_into) {
    sum_into(FloatSums{volume.row(y), scale});
  });
  return volume;
}

namespace {
// Codes per unit of an integer box sum: as many as 16 bits allow.
int CodesPerUnit(const MatchingCostOptions& options, const IntegerCosts& integer) {
  const int side = 2 * options.window_radius + 1;
  return 65535 / (integer.largest * side * side);
}
}  // namespace

float QuantizedCostPerCode(const MatchingCostOptions& options, int channels) {
  if (const auto integer = FindIntegerCosts(options, channels)) {
    const int side = 2 * options.window_radius + 1;
    return integer->unit / float(side * side * CodesPerUnit(options, *integer));
  }
  return options.max_pixel_cost() / 65535.0f;
}

void ForEachQuantizedCostRow(
    const ImageU8& left, const ImageU8& right, const MatchingCostOptions& options,
    const std::function<void(int y, const std::uint16_t* codes)>& consume) {
  CheckPair(left, right, options);
  const std::size_t row_size = std::size_t(left.width()) * options.num_disparities();
  const auto consume_row = [&](int y, const auto& sums) {
    thread_local std::vector<std::uint16_t> codes;
    codes.resize(row_size);
    sums(codes.data());
    consume(y, codes.data());
  };
  if (const auto integer = FindIntegerCosts(options, left.channels())) {
    const auto codes_per_unit = std::uint16_t(CodesPerUnit(options, *integer));
    ComputeCosts<std::uint16_t>(left, right, options, &*integer, [&](int y, const auto& sum_into) {
      consume_row(y, [&](std::uint16_t* out) { sum_into(IntegerSums{out, codes_per_unit}); });
    });
    return;
  }
  const float scale = BoxScale(options), codes_per_cost = 65535.0f / options.max_pixel_cost();
  ComputeCosts<float>(left, right, options, nullptr, [&](int y, const auto& sum_into) {
    consume_row(y, [&](std::uint16_t* out) { sum_into(CodeSums{out, scale, codes_per_cost}); });
  });
}

}  // namespace rayset::stereo
