#include "rayset/stereo/metrics.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset::stereo {
namespace {
bool Known(float gt) { return std::isfinite(gt) && gt > 0; }
}  // namespace

DisparityMetrics EvaluateDisparity(const ImageF& disparity_px, const ImageF& ground_truth_px,
                                   int min_x) {
  CheckInput(disparity_px.width() == ground_truth_px.width() &&
                 disparity_px.height() == ground_truth_px.height(),
             "disparity map is {}x{} but ground truth is {}x{}", disparity_px.width(),
             disparity_px.height(), ground_truth_px.width(), ground_truth_px.height());
  DisparityMetrics m;
  for (int y = 0; y < disparity_px.height(); ++y) {
    const float* d = disparity_px.row(y);
    const float* g = ground_truth_px.row(y);
    for (int x = std::max(min_x, 0); x < disparity_px.width(); ++x) {
      if (!Known(g[x])) continue;
      ++m.known;
      if (!std::isfinite(d[x])) {
        ++m.bad1;
        ++m.bad2;
        continue;
      }
      ++m.given;
      const float error = std::abs(d[x] - g[x]);
      m.given_error += error > 1;
      m.bad1 += error > 1;
      m.bad2 += error > 2;
    }
  }
  return m;
}

ImageU8 ColorizeDisparity(const ImageF& disparity_px, float min_disparity, float max_disparity) {
  const int w = disparity_px.width(), h = disparity_px.height();
  cv::Mat grey(h, w, CV_8UC1), colour;
  const float span = std::max(max_disparity - min_disparity, 1e-6f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = disparity_px.at(x, y);
      const float t = std::isfinite(d) ? std::clamp((d - min_disparity) / span, 0.0f, 1.0f) : 0;
      grey.at<std::uint8_t>(y, x) = std::uint8_t(std::lround(255 * t));
    }
  cv::applyColorMap(grey, colour, cv::COLORMAP_JET);
  ImageU8 out(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const cv::Vec3b bgr = colour.at<cv::Vec3b>(y, x);
      const bool has = std::isfinite(disparity_px.at(x, y));
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = has ? bgr[2 - c] : 0;
    }
  return out;
}

ImageU8 ColorizeReliability(const ImageF& reliability, float max_reliability) {
  ImageU8 out(reliability.width(), reliability.height(), 1);
  for (int y = 0; y < reliability.height(); ++y)
    for (int x = 0; x < reliability.width(); ++x) {
      const float r = reliability.at(x, y);
      const float t = std::isnan(r) || r <= 0 ? 0 : std::min(r / max_reliability, 1.0f);
      out.at(x, y) = std::uint8_t(std::lround(255 * t));
    }
  return out;
}

ImageU8 BadPixelImage(const ImageF& disparity_px, const ImageF& ground_truth_px) {
  CheckInput(disparity_px.width() == ground_truth_px.width() &&
                 disparity_px.height() == ground_truth_px.height(),
             "disparity map is {}x{} but ground truth is {}x{}", disparity_px.width(),
             disparity_px.height(), ground_truth_px.width(), ground_truth_px.height());
  ImageU8 out(disparity_px.width(), disparity_px.height(), 3);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      const float d = disparity_px.at(x, y), g = ground_truth_px.at(x, y);
      std::uint8_t rgb[3] = {128, 128, 128};
      if (Known(g)) {
        if (!std::isfinite(d)) {
          rgb[0] = rgb[1] = rgb[2] = 0;
        } else if (std::abs(d - g) > 1) {
          rgb[0] = 255;
          rgb[1] = rgb[2] = 0;
        } else {
          rgb[0] = rgb[1] = rgb[2] = 255;
        }
      }
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = rgb[c];
    }
  return out;
}

}  // namespace rayset::stereo
