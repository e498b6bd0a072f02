#include "rayset/stereo/slant_gaps.h"

#include <algorithm>

namespace rayset::stereo {
namespace {

// Closes the gaps of one view whose neighbours differ by `step` (+1: left view, −1: right view).
// A closed pixel is never a neighbour that another gap needs (both of those are matched before),
// so the scan can write in place.
std::int64_t CloseGaps(DisparityIndexImage& view, ImageF& reliability, int step) {
  std::int64_t closed = 0;
  for (int y = 0; y < view.height(); ++y) {
    DisparityIndex* row = view.row(y);
    float* r = reliability.row(y);
    for (int x = 1; x + 1 < view.width(); ++x) {
      if (row[x] != kNoDisparity || row[x - 1] == kNoDisparity || row[x + 1] == kNoDisparity ||
          row[x + 1] - row[x - 1] != step)
        continue;
      row[x] = std::min(row[x - 1], row[x + 1]);
      r[x] = std::min(r[x - 1], r[x + 1]);
      ++closed;
    }
  }
  return closed;
}

}  // namespace

std::int64_t CloseSlantGaps(DisparityIndexImage& left, ImageF& left_reliability,
                            DisparityIndexImage& right, ImageF& right_reliability) {
  return CloseGaps(left, left_reliability, 1) + CloseGaps(right, right_reliability, -1);
}

}  // namespace rayset::stereo
