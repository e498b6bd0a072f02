#include "rayset/stereo/disparity_index_image.h"

#include <limits>

#include "rayset/core/parallel.h"

namespace rayset::stereo {

void ToDisparityPx(const DisparityIndex* index, int width, int min_disparity, float* px) {
  for (int x = 0; x < width; ++x)
    px[x] = index[x] == kNoDisparity ? std::numeric_limits<float>::infinity()
                                     : float(min_disparity + index[x]);
}

ImageF ToDisparityPx(const DisparityIndexImage& index, int min_disparity) {
  ImageF out = ImageF::Uninitialized(index.width(), index.height(), 1);
  ParallelFor(0, index.height(), [&](std::int64_t y) {
    ToDisparityPx(index.row(int(y)), index.width(), min_disparity, out.row(int(y)));
  });
  return out;
}

}  // namespace rayset::stereo
