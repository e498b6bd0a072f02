#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>

namespace rayset::stereo {

// Index of a disparity inside a searched range [min_disparity, min_disparity + D); kNoDisparity
// marks a pixel without a value (not in G_s, §5.1.1).
using DisparityIndex = std::int16_t;
inline constexpr DisparityIndex kNoDisparity = -1;

// The disparity space of a rectified pair (§5.3): one cost per match <x, d> of the left image,
// the match of left pixel x with right pixel x − d, d = min_disparity + k. Row y holds
// width × D costs, pixel x's D costs contiguous at [x · D]. The right view reads the same cells
// skewed: right pixel q at disparity index k is cell (q + d, k). Costs are floats (+inf marks a
// forbidden match); 16-bit codes are streamed a row at a time (ForEachQuantizedCostRow).
template <typename Cost>
class BasicCostVolume {
 public:
  BasicCostVolume() = default;
  // The cells are left uninitialised: the volume is large (Aloe at full size: 1282 × 1110 × 240
  // floats, 1.4 GB) and whoever creates it writes every cell anyway.
  BasicCostVolume(int width, int height, int min_disparity, int num_disparities);

  int width() const { return width_; }
  int height() const { return height_; }
  int min_disparity() const { return min_disparity_; }
  int num_disparities() const { return num_disparities_; }
  int max_disparity() const { return min_disparity_ + num_disparities_ - 1; }

  Cost* row(int y) { return data_.get() + std::size_t(y) * row_size(); }
  const Cost* row(int y) const { return data_.get() + std::size_t(y) * row_size(); }
  Cost* cell(int x, int y) { return row(y) + std::size_t(x) * num_disparities_; }
  const Cost* cell(int x, int y) const { return row(y) + std::size_t(x) * num_disparities_; }
  Cost& at(int x, int y, int k) { return cell(x, y)[k]; }
  Cost at(int x, int y, int k) const { return cell(x, y)[k]; }
  std::size_t row_size() const { return std::size_t(width_) * num_disparities_; }

  // Row y as the right view reads it (SkewRow).
  void SkewedRow(int y, Cost outside_cost, Cost* out) const;

 private:
  int width_ = 0;
  int height_ = 0;
  int min_disparity_ = 0;
  int num_disparities_ = 0;
  struct Free {
    void operator()(Cost* p) const { std::free(p); }
  };
  std::unique_ptr<Cost[], Free> data_;
};

using CostVolume = BasicCostVolume<float>;
extern template class BasicCostVolume<float>;

// A row of a disparity space (`width` pixels × `num_disparities` costs, as BasicCostVolume::row)
// as the right view reads it, in the same layout: right pixel q's costs contiguous at [q · D],
// cell (q + min_disparity + k, k) at [q · D + k], `outside_cost` where that cell lies beyond the
// row. For floats and 16-bit codes. Right pixels [first, end) only (and up to a vector's
// worth either side); end −1: to the end of the row.
template <typename Cost>
void SkewRow(const Cost* row, int width, int min_disparity, int num_disparities, Cost outside_cost,
             Cost* out, int first = 0, int end = -1);

}  // namespace rayset::stereo
