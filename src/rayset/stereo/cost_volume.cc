#include "rayset/stereo/cost_volume.h"

#include <sys/mman.h>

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

}  // namespace rayset::stereo
