#include "rayset/stereo/cost_volume.h"

#include <limits>

#include "rayset/core/error.h"

namespace rayset::stereo {

CostVolume::CostVolume(int width, int height, int min_disparity, int num_disparities, float fill)
    : width_(width),
      height_(height),
      min_disparity_(min_disparity),
      num_disparities_(num_disparities) {
  CheckInput(width > 0 && height > 0, "cost volume size {}x{} must be positive", width, height);
  CheckInput(num_disparities > 0 && num_disparities <= std::numeric_limits<DisparityIndex>::max(),
             "number of disparities {} must lie in [1, {}]", num_disparities,
             std::numeric_limits<DisparityIndex>::max());
  data_.assign(std::size_t(width) * height * num_disparities, fill);
}

}  // namespace rayset::stereo
