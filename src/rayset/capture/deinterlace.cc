#include "rayset/capture/deinterlace.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset::capture {

ImageU8 ExtractField(const ImageU8& frame, bool upper) {
  const int w = frame.width(), h = frame.height(), c = frame.channels();
  CheckInput(w % 2 == 0 && h % 2 == 0 && w >= 4 && h >= 4,
             "an interlaced frame must have an even size of at least 4x4, this one is {}x{}", w, h);
  const int lines = h / 2;
  // Field line m has its centre at frame y = 2m + p + 0.5 (p = 0 for the upper field, 1 for the
  // lower); picture line j must sit at frame y = 2j + 1, i.e. at field line j + 0.25 (upper) or
  // j − 0.25 (lower): a blend of two field lines with weights 3/4 and 1/4.
  const int parity = upper ? 0 : 1;
  const int step = upper ? 1 : -1;
  cv::Mat blended(lines, w, CV_8UC(c));
  for (int j = 0; j < lines; ++j) {
    const int near_line = j, far_line = std::clamp(j + step, 0, lines - 1);
    const std::uint8_t* a = frame.row(2 * near_line + parity);
    const std::uint8_t* b = frame.row(2 * far_line + parity);
    std::uint8_t* out = blended.ptr<std::uint8_t>(j);
    for (int i = 0; i < w * c; ++i) out[i] = std::uint8_t((3 * a[i] + b[i] + 2) / 4);
  }
  cv::Mat picture;
  cv::resize(blended, picture, cv::Size(w / 2, lines), 0, 0, cv::INTER_AREA);
  return FromMat<std::uint8_t>(picture);
}

}  // namespace rayset::capture
