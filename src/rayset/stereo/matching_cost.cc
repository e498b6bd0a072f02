#include "rayset/stereo/matching_cost.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <experimental/simd>
#if defined(__AVX512BITALG__) && defined(__AVX512BW__)
#include <immintrin.h>
#endif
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

// The set bits of each lane.
Uint16V CountBits(Uint16V v) {
#if defined(__AVX512BITALG__) && defined(__AVX512BW__)
  if constexpr (Uint16V::size() == 32) return Uint16V(_mm512_popcnt_epi16(static_cast<__m512i>(v)));
#endif
  v = v - ((v >> 1) & 0x5555);
  v = (v & 0x3333) + ((v >> 2) & 0x3333);
  v = (v + (v >> 4)) & 0x0f0f;
  return (v + (v >> 8)) & 0x001f;
}

// One scanline's samples of one channel and, for Birchfield–Tomasi, the range spanned by the
// linear interpolation half a pixel either side: [lo, hi] ∋ I(x). All three doubled, so that
// they and the dissimilarities are integers; 16-bit lanes compute twice as many as floats.
// `reversed`: pixel x written at index width − 1 − x. `samples`: scratch of width + 2.
void FillRange(const std::uint8_t* row, int width, int channels, int channel,
               bool sampling_insensitive, bool reversed, std::int16_t* samples, std::int16_t* value,
               std::int16_t* lo, std::int16_t* hi) {
  // The channel's samples with the border replicated: samples[x + 1] = I(x).
  const std::uint8_t* in = row + channel;
  for (int x = 0; x < width; ++x) samples[x + 1] = in[x * channels];
  samples[0] = samples[1];
  samples[width + 1] = samples[width];
  const int last = width - 1;
  for (int x = 0; x < width; ++x) {
    const int v = samples[x + 1];
    const int minus = sampling_insensitive ? v + samples[x] : 2 * v;
    const int plus = sampling_insensitive ? v + samples[x + 2] : 2 * v;
    const int i = reversed ? last - x : x;
    value[i] = std::int16_t(2 * v);
    lo[i] = std::int16_t(std::min(2 * v, std::min(minus, plus)));
    hi[i] = std::int16_t(std::max(2 * v, std::max(minus, plus)));
  }
}

// Where SumRows puts its sums: floats times a scale, 16-bit codes rounded to the nearest code,
// or integer sums as they are (ForEachQuantizedCostRow), written as they are summed rather than
// in a second pass.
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
  using Cell = std::uint16_t;
  void Store(std::size_t i, const Uint16V& sums) const {
    sums.copy_to(out + i, stdx::element_aligned);
  }
  void Store(std::size_t i, const Uint16V& sums, std::size_t count) const {
    for (std::size_t l = 0; l < count; ++l) out[i + l] = sums[l];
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

// to[i] = from[i] + add[i] − subtract[i] for i < n, a whole number of vectors: the sum of a
// sliding window from that of the window before. Integer sums of 5 cells each way take 10
// reads per cell; sliding takes 4. 16-bit lanes wrap, but every window's sum fits 16 bits, so
// each is exact. `to` may be `from` or overlap its lanes past the ones that matter.
void Slide(const std::uint16_t* from, const std::uint16_t* add, const std::uint16_t* subtract,
           std::uint16_t* to, std::size_t n) {
  constexpr std::size_t lanes = Uint16V::size();
  for (std::size_t i = 0; i < n; i += lanes) {
    const auto load = [&](const std::uint16_t* p) { return Uint16V(p + i, stdx::element_aligned); };
    (load(from) + load(add) - load(subtract)).copy_to(to + i, stdx::element_aligned);
  }
}

// Pixel costs as integers, cost = unit · (colour · min(S, truncation) + census · bits) with S the
// doubled dissimilarity summed over the channels: where the two weights are small whole
// multiples of one unit (the defaults: 0.05, 1 and 4) and the box sum of the largest pixel cost
// fits 16 bits. Integer sums are exact in any order and take half the bytes and lanes of floats.
struct IntegerCosts {
  float unit = 0;
  int colour = 0, census = 0, truncation = 0;
  int largest = 0;  // of a pixel
  // Codes per unit: as many as 16 bits allow for the box sum of the largest pixel cost.
  int codes_per_unit = 0;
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
    costs.codes_per_unit = 65535 / (costs.largest * box);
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
// pixel costs live in a ring of the 2 r + 2 cells (rounded up to a power of two) that a window
// and the pixel it leaves behind span, which stays in the L1 cache. Integer costs are codes: the
// units times IntegerCosts::codes_per_unit, so that their sums need no scaling.
template <typename Cell>
class WindowSums {
 public:
  // `integer`: the pixel costs as integer codes (Cell = std::uint16_t), else floats.
  WindowSums(const ImageU8& left, const ImageU8& right, CensusRows left_census,
             CensusRows right_census, const MatchingCostOptions& options,
             const IntegerCosts* integer);

  // Row y's sums into out: W cells of D costs, followed by a vector of scratch.
  void SumRow(int y, Cell* out);

 private:
  static constexpr int kCellLanes = int(stdx::native_simd<Cell>::size());
  // Pixel x's costs into cell[0, D).
  void PixelCosts(int x, Cell* cell);
  Cell* RingCell(int x) { return cells_.data() + std::size_t(x & (ring_ - 1)) * cell_stride_; }
  // Part p of `code`, bits [16 p, 16 p + 16).
  static std::uint16_t Part(std::uint64_t code, int p) { return std::uint16_t(code >> (16 * p)); }

  const ImageU8& left_;
  const ImageU8& right_;
  const CensusRows left_census_, right_census_;
  const MatchingCostOptions& options_;
  const IntegerCosts* integer_;
  const int width_, channels_, num_d_, radius_, census_radius_x_;
  const float truncation_sum_, colour_scale_;
  const int colour_codes_, census_codes_;  // per unit of each term, integer costs only
  const Cell outside_;
  // Reversed index W − 1 − x_right of every right pixel a vector of left pixel x reads.
  const std::size_t padded_;
  const std::size_t cell_stride_;  // D rounded up to whole vectors

  // The census bits inside the image, per column. The right scanline's, and its codes, in 16-bit
  // parts (Part), part p of every column in a row of padded_: 16-bit lanes count the differing
  // bits of twice as many matches per instruction as 64-bit codes, and need no conversion to the
  // 16-bit costs.
  static constexpr int kParts = 4;
  std::vector<std::uint64_t> inside_;
  std::vector<std::uint16_t> right_inside_;
  // Per channel: value, lo and hi of the left scanline, then of the reversed right one.
  std::vector<std::int16_t> left_ranges_, right_ranges_;
  std::vector<std::int16_t> samples_;  // FillRange's scratch
  // Float costs only, per k: the colour dissimilarity summed over the channels, and the census
  // bits that differ.
  std::vector<std::int16_t> colour_;
  std::vector<std::uint16_t> differing_;
  const std::uint64_t* left_codes_ = nullptr;  // of the row being summed
  std::vector<std::uint16_t> right_codes_;     // reversed, in parts
  const int ring_;                             // cells in the ring of pixel costs
  std::vector<Cell> cells_;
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
      census_radius_x_(options.census_radius_x),
      truncation_sum_(options.truncation * float(channels_)),
      colour_scale_(options.colour_weight / float(channels_)),
      colour_codes_(integer != nullptr ? integer->colour * integer->codes_per_unit : 0),
      census_codes_(integer != nullptr ? integer->census * integer->codes_per_unit : 0),
      outside_(integer != nullptr ? Cell(integer->largest * integer->codes_per_unit)
                                  : Cell(options.max_pixel_cost())),
      padded_(std::size_t(width_ + options.min_disparity + num_d_ + kInt16Lanes)),
      cell_stride_(std::size_t(num_d_ + kCellLanes - 1) / kCellLanes * kCellLanes),
      left_ranges_(3 * channels_ * std::size_t(width_)),
      right_ranges_(3 * channels_ * padded_),
      samples_(width_ + 2),
      colour_(num_d_ + kInt16Lanes),
      differing_(num_d_ + kInt16Lanes),
      ring_(int(std::bit_ceil(unsigned(2 * radius_ + 2)))),
      cells_(ring_ * cell_stride_),
      window_(2 * radius_ + 1) {
  if (left_census.codes == nullptr) return;
  inside_.resize(width_);
  right_inside_.resize(kParts * padded_);
  right_codes_.resize(kParts * padded_);
  for (int x = 0; x < width_; ++x) {
    inside_[x] = CensusInsideBits(x, width_, options.census_radius_x, options.census_radius_y);
    for (int p = 0; p < kParts; ++p)
      right_inside_[p * padded_ + width_ - 1 - x] = Part(inside_[x], p);
  }
}

template <typename Cell>
void WindowSums<Cell>::SumRow(int y, Cell* out) {
  const bool bt = options_.dissimilarity == Dissimilarity::kBirchfieldTomasi;
  const std::size_t w = std::size_t(width_);
  for (int c = 0; c < channels_; ++c) {
    std::int16_t* l = left_ranges_.data() + 3 * c * w;
    FillRange(left_.row(y), width_, channels_, c, bt, false, samples_.data(), l, l + w, l + 2 * w);
    std::int16_t* r = right_ranges_.data() + 3 * c * padded_;
    FillRange(right_.row(y), width_, channels_, c, bt, true, samples_.data(), r, r + padded_,
              r + 2 * padded_);
  }
  if (left_census_.codes != nullptr) {
    left_codes_ = left_census_.row(y);
    const std::uint64_t* right_codes = right_census_.row(y);
    for (int x = 0; x < width_; ++x)
      for (int p = 0; p < kParts; ++p)
        right_codes_[p * padded_ + width_ - 1 - x] = Part(right_codes[x], p);
  }

  const int last = width_ - 1;
  if constexpr (std::is_same_v<Cell, float>) {
    // Every window summed in full, in a fixed order.
    int summed = 0;  // next pixel whose window to sum
    for (int x = 0; x < width_; ++x) {
      PixelCosts(x, RingCell(x));
      // Pixel x completes the window of x − r; the last one completes all remaining windows.
      for (const int complete = x < last ? x - radius_ : x; summed <= complete; ++summed) {
        for (int j = -radius_; j <= radius_; ++j)
          window_[j + radius_] = RingCell(std::clamp(summed + j, 0, last));
        // Whole vectors: the spill into the next cell is overwritten by its own sums.
        SumRows(window_.data(), 2 * radius_ + 1, cell_stride_,
                FloatSums{out + std::size_t(summed) * num_d_});
      }
    }
  } else {
    // The first window summed, each further one slid from the one before it. Whole vectors:
    // the spill into the next cell is overwritten by its own sums.
    const int first = std::min(radius_, last);
    for (int x = 0; x <= first; ++x) PixelCosts(x, RingCell(x));
    for (int j = -radius_; j <= radius_; ++j)
      window_[j + radius_] = RingCell(std::clamp(j, 0, last));
    SumRows(window_.data(), 2 * radius_ + 1, cell_stride_, IntegerSums{out});
    for (int x = 1; x < width_; ++x) {
      const int enters = x + radius_, leaves = std::max(0, x - radius_ - 1);
      if (enters <= last) PixelCosts(enters, RingCell(enters));
      Cell* sums = out + std::size_t(x) * num_d_;
      Slide(sums - num_d_, RingCell(std::min(enters, last)), RingCell(leaves), sums, cell_stride_);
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
  const bool census = left_census_.codes != nullptr;
  const bool left_inside_all = x >= census_radius_x_ && x < width_ - census_radius_x_;
  Uint16V code[kParts], inside[kParts];
  if (census)
    for (int p = 0; p < kParts; ++p) {
      code[p] = Part(left_codes_[x], p);
      inside[p] = Part(inside_[x], p);
    }
  // A vector of k at a time, the last one past k_end: the cells there are overwritten below.
  for (int k = 0; k < k_end; k += kInt16Lanes) {
    Int16V colour = 0;
    for (int c = 0; c < channels_; ++c) {
      const std::int16_t* l = left_ranges_.data() + 3 * c * w + x;
      const Int16V lv = l[0], llo = l[w], lhi = l[2 * w];
      const std::int16_t* r = right_ranges_.data() + 3 * c * padded_ + base + k;
      const Int16V rv(r, stdx::element_aligned), rlo(r + padded_, stdx::element_aligned),
          rhi(r + 2 * padded_, stdx::element_aligned);
      // Birchfield–Tomasi: the smaller of the two one-sided distances.
      const Int16V left_to_right = stdx::max(stdx::max(Int16V(0), lv - rhi), rlo - lv);
      const Int16V right_to_left = stdx::max(stdx::max(Int16V(0), rv - lhi), llo - rv);
      colour += stdx::min(left_to_right, right_to_left);
    }
    Uint16V differing = 0;
    if (census) {
      // Away from the borders every bit lies inside both windows, and the masks' loads are
      // saved: they cost a quarter of the whole.
      const int right_first = x - min_d - (k + kInt16Lanes - 1), right_last = x - min_d - k;
      const bool inside_both = left_inside_all && right_first >= census_radius_x_ &&
                               right_last < width_ - census_radius_x_;
      for (int p = 0; p < kParts; ++p) {
        const std::size_t i = p * padded_ + base + k;
        const Uint16V right(right_codes_.data() + i, stdx::element_aligned);
        if (inside_both) {
          differing += CountBits(code[p] ^ right);
        } else {
          const Uint16V right_inside(right_inside_.data() + i, stdx::element_aligned);
          differing += CountBits((code[p] ^ right) & inside[p] & right_inside);
        }
      }
    }
    if constexpr (std::is_same_v<Cell, std::uint16_t>) {
      const auto truncated = stdx::static_simd_cast<Uint16V>(
          stdx::min(colour, Int16V(std::int16_t(integer_->truncation))));
      const Uint16V costs = Cell(colour_codes_) * truncated + Cell(census_codes_) * differing;
      costs.copy_to(cell + k, stdx::element_aligned);
    } else {
      colour.copy_to(colour_.data() + k, stdx::element_aligned);
      differing.copy_to(differing_.data() + k, stdx::element_aligned);
    }
  }
  if constexpr (std::is_same_v<Cell, float>) {
    for (int k = 0; k < k_end; ++k) {
      // Halved back, a sum is exactly the float sum of the channels' dissimilarities it replaces.
      const float colour = colour_scale_ * std::min(0.5f * float(colour_[k]), truncation_sum_);
      cell[k] = AddCensus(colour, options_.census_weight, differing_[k]);
    }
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

// The costs of a checked pair, row by row, as floats or (given `integer`) integer codes. Floats:
// write_row(y, sum_into) receives a function that writes row y's box sums (width × D of them) to
// the FloatSums or CodeSums it is given. Codes: write_row(y, codes) receives the row's codes.
template <typename Cell, typename WriteRow>
void ComputeCosts(const ImageU8& left, const ImageU8& right, const MatchingCostOptions& options,
                  const IntegerCosts* integer, const WriteRow& write_row) {
  const int width = left.width(), height = left.height(), num_d = options.num_disparities();
  const int r = options.window_radius;
  const bool census = options.census_weight > 0;
  constexpr bool kFloat = std::is_same_v<Cell, float>;
  constexpr std::size_t lanes = stdx::native_simd<Cell>::size();
  const std::size_t row_size = std::size_t(width) * num_d;
  const std::size_t padded_row_size = (row_size + lanes - 1) / lanes * lanes + lanes;

  // Each chunk of output rows keeps the horizontal sums of the rows its vertical window still
  // needs in a ring, so that the volume is written once: the window's 2 r + 1 rows, and for the
  // sliding integer sums the row the window leaves behind. A chunk recomputes the 2 r rows it
  // shares with its neighbours; four chunks per thread keep both that and the imbalance small.
  const int ring_rows = kFloat ? 2 * r + 1 : 2 * r + 2;
  const int chunk_rows = std::max(1, (height + 4 * NumThreads() - 1) / (4 * NumThreads()));
  ParallelFor(0, (height + chunk_rows - 1) / chunk_rows, [&](std::int64_t chunk) {
    thread_local std::vector<Cell> ring, slid;  // slid: the codes of the row being written
    ring.resize(ring_rows * padded_row_size);
    if constexpr (!kFloat) slid.resize(padded_row_size);
    std::vector<const Cell*> window(2 * r + 1);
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
    const auto row = [&](int y) { return ring_row(std::clamp(y, 0, height - 1)); };
    for (int y = begin, next = std::max(0, begin - r); y < end; ++y) {
      for (; next <= std::min(height - 1, y + r); ++next) sums.SumRow(next, ring_row(next));
      if (kFloat || y == begin)
        for (int j = -r; j <= r; ++j) window[j + r] = row(y + j);
      if constexpr (kFloat) {
        write_row(y, [&](const auto& sums) { SumRows(window.data(), 2 * r + 1, row_size, sums); });
      } else {
        // The chunk's first row summed, each further one slid from the one before it.
        if (y == begin)
          SumRows(window.data(), 2 * r + 1, row_size, IntegerSums{slid.data()});
        else
          Slide(slid.data(), row(y + r), row(y - r - 1), slid.data(), padded_row_size - lanes);
        write_row(y, static_cast<const Cell*>(slid.data()));
      }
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

namespace {}  // namespace

float QuantizedCostPerCode(const MatchingCostOptions& options, int channels) {
  if (const auto integer = FindIntegerCosts(options, channels)) {
    const int side = 2 * options.window_radius + 1;
    return integer->unit / float(side * side * integer->codes_per_unit);
  }
  return options.max_pixel_cost() / 65535.0f;
}

void ForEachQuantizedCostRow(
    const ImageU8& left, const ImageU8& right, const MatchingCostOptions& options,
    const std::function<void(int y, const std::uint16_t* codes)>& consume) {
  CheckPair(left, right, options);
  if (const auto integer = FindIntegerCosts(options, left.channels())) {
    ComputeCosts<std::uint16_t>(left, right, options, &*integer, consume);
    return;
  }
  const std::size_t row_size = std::size_t(left.width()) * options.num_disparities();
  const float scale = BoxScale(options), codes_per_cost = 65535.0f / options.max_pixel_cost();
  ComputeCosts<float>(left, right, options, nullptr, [&](int y, const auto& sum_into) {
    thread_local std::vector<std::uint16_t> codes;
    codes.resize(row_size);
    sum_into(CodeSums{codes.data(), scale, codes_per_cost});
    consume(y, codes.data());
  });
}

}  // namespace rayset::stereo
