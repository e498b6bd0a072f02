#include "rayset/stereo/cost_volume.h"

#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <experimental/simd>
#include <limits>
#include <new>

#include "rayset/core/error.h"

namespace rayset::stereo {

namespace {
namespace stdx = std::experimental;

// Transparent huge pages for the volume: a 4 KiB page fault per 1024 float cells costs about as
// much as computing the cells (Aloe at half size: 34 M cells, a third of the unambiguous run's
// time).
void* AllocateHugePageBacked(std::size_t bytes) {
  constexpr std::size_t kHugePage = std::size_t(2) << 20;
  bytes = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, bytes);
  if (p == nullptr) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without it the volume still works
  return p;
}
}  // namespace

template <typename Cost>
BasicCostVolume<Cost>::BasicCostVolume(int width, int height, int min_disparity,
                                       int num_disparities)
    : width_(width),
      height_(height),
      min_disparity_(min_disparity),
      num_disparities_(num_disparities) {
  CheckInput(width > 0 && height > 0, "cost volume size {}x{} must be positive", width, height);
  CheckInput(num_disparities > 0 && num_disparities <= std::numeric_limits<DisparityIndex>::max(),
             "number of disparities {} must lie in [1, {}]", num_disparities,
             std::numeric_limits<DisparityIndex>::max());
  data_.reset(static_cast<Cost*>(
      AllocateHugePageBacked(std::size_t(width) * height * num_disparities * sizeof(Cost))));
}

template <typename Cost>
void BasicCostVolume<Cost>::SkewedRow(int y, Cost outside_cost, Cost* out) const {
  SkewRow(row(y), width_, min_disparity_, num_disparities_, outside_cost, out);
}

template <typename Cost>
void SkewRow(const Cost* in, int width, int min_disparity, int num_disparities, Cost outside_cost,
             Cost* out, int first, int end) {
  using Vector = stdx::native_simd<Cost>;
  constexpr int kLanes = int(Vector::size());
  const int num_d = num_disparities;
  // out[q · D + k] = in[(q + d_min + k) · D + k]: along k, the cells come from consecutive left
  // pixels. A tile of kLanes right pixels × kLanes disparities takes its cells from 2 kLanes − 1
  // contiguous vectors, row r of them being left pixel q0 + d_min + k0 + r; output row i wants
  // lane k of row i + k, which log2(kLanes) stages of "lanes with bit s take row r + 2^s" build
  // (a barrel shifter). Hardware gathers of the diagonals took three times as long.
  std::array<typename Vector::mask_type, 8> bit_set;
  int stages = 0;
  for (int step = 1; step < kLanes; step *= 2, ++stages)
    bit_set[stages] = Vector([step](int lane) { return Cost(lane & step); }) > Cost(0);
  const int tiled_q = width / kLanes * kLanes, tiled_k = num_d / kLanes * kLanes;
  // Whole tiles from the one that holds `first` to the one that holds end − 1.
  const int first_tile = first / kLanes * kLanes;
  const int end_tile = end < 0 ? width : std::min(width, (end + kLanes - 1) / kLanes * kLanes);
  std::array<Vector, 2 * kLanes - 1> v;
  for (int k0 = 0; k0 < tiled_k; k0 += kLanes)
    for (int q0 = first_tile; q0 < std::min(tiled_q, end_tile); q0 += kLanes) {
      for (int r = 0; r < 2 * kLanes - 1; ++r) {
        const int x = q0 + min_disparity + k0 + r;
        v[r] = x < width ? Vector(in + std::size_t(x) * num_d + k0, stdx::element_aligned)
                         : Vector(outside_cost);
      }
      for (int s = 0, step = 1; s < stages; ++s, step *= 2)
        for (int r = 0; r + step < 2 * kLanes - 1; ++r) stdx::where(bit_set[s], v[r]) = v[r + step];
      for (int i = 0; i < kLanes; ++i)
        v[i].copy_to(out + std::size_t(q0 + i) * num_d + k0, stdx::element_aligned);
    }
  // The cells outside the tiles, one by one.
  for (int q = first_tile; q < end_tile; ++q)
    for (int k = q < tiled_q ? tiled_k : 0; k < num_d; ++k) {
      const int x = q + min_disparity + k;
      out[std::size_t(q) * num_d + k] = x < width ? in[std::size_t(x) * num_d + k] : outside_cost;
    }
}

template class BasicCostVolume<float>;
template void SkewRow(const float*, int, int, int, float, float*, int, int);
template void SkewRow(const std::uint16_t*, int, int, int, std::uint16_t, std::uint16_t*, int, int);

}  // namespace rayset::stereo
