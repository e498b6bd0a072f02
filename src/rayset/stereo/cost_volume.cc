#include "rayset/stereo/cost_volume.h"

#include <immintrin.h>
#include <sys/mman.h>

#include <algorithm>
#include <limits>
#include <new>

#include "rayset/core/error.h"

namespace rayset::stereo {

namespace {
// Transparent huge pages for the volume: a 4 KiB page fault per 1024 cells costs about as much
// as computing the cells (Aloe at half size: 34 M cells, a third of the unambiguous run's time).
float* AllocateHugePageBacked(std::size_t count) {
  constexpr std::size_t kHugePage = std::size_t(2) << 20;
  const std::size_t bytes = (count * sizeof(float) + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, bytes);
  if (p == nullptr) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without it the volume still works
  return static_cast<float*>(p);
}
// out[i] = base[i · stride] for i < count; a hardware gather reads the diagonal of a skewed row
// about twice as fast as scalar loads.
void GatherStrided(const float* base, int stride, int count, float* out) {
  int i = 0;
#ifdef __AVX512F__
  const __m512i step =
      _mm512_mullo_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                         _mm512_set1_epi32(stride));
  for (; i + 16 <= count; i += 16)
    _mm512_storeu_ps(out + i, _mm512_mask_i32gather_ps(_mm512_setzero_ps(), 0xFFFF, step,
                                                       base + std::size_t(i) * stride, 4));
#endif
  for (; i < count; ++i) out[i] = base[std::size_t(i) * stride];
}
}  // namespace

CostVolume::CostVolume(int width, int height, int min_disparity, int num_disparities)
    : width_(width),
      height_(height),
      min_disparity_(min_disparity),
      num_disparities_(num_disparities) {
  CheckInput(width > 0 && height > 0, "cost volume size {}x{} must be positive", width, height);
  CheckInput(num_disparities > 0 && num_disparities <= std::numeric_limits<DisparityIndex>::max(),
             "number of disparities {} must lie in [1, {}]", num_disparities,
             std::numeric_limits<DisparityIndex>::max());
  data_.reset(AllocateHugePageBacked(std::size_t(width) * height * num_disparities));
}

void CostVolume::SkewedRow(int y, float outside_cost, float* out) const {
  const int num_d = num_disparities_;
  const float* in = row(y);
  for (int q = 0; q < width_; ++q) {
    float* cell = out + std::size_t(q) * num_d;
    // Cell (q + d_min + k, k) lies (num_d + 1) · k floats after cell (q + d_min, 0).
    const float* diagonal = in + std::size_t(q + min_disparity_) * num_d;
    const int inside = std::clamp(width_ - q - min_disparity_, 0, num_d);
    GatherStrided(diagonal, num_d + 1, inside, cell);
    std::fill(cell + inside, cell + num_d, outside_cost);
  }
}

}  // namespace rayset::stereo
