#include "rayset/video/stereo_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"
#include "rayset/video/optical_flow.h"

namespace rayset::video {
namespace {

constexpr float kUnassigned = std::numeric_limits<float>::infinity();

cv::Mat Gray(const ImageU8& image) {
  cv::Mat gray;
  cv::cvtColor(ToMat(image), gray,
               image.channels() == 3 ? cv::COLOR_RGB2GRAY : cv::COLOR_RGBA2GRAY);
  return gray;
}

// Where each pixel of `from` goes in `to`, NaN where the flow back misses the pixel by more than
// `round_trip_px`.
cv::Mat ConsistentFlow(const cv::Mat& from, const cv::Mat& to, double round_trip_px) {
  const OpticalFlow& flow = LoadOpticalFlow();
  cv::Mat forward, backward;
  flow.dense(from, to, &forward);
  flow.dense(to, from, &backward);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < forward.rows; ++y)
    for (int x = 0; x < forward.cols; ++x) {
      cv::Vec2f& f = forward.at<cv::Vec2f>(y, x);
      const int tx = int(std::lround(x + f[0])), ty = int(std::lround(y + f[1]));
      if (tx < 0 || ty < 0 || tx >= forward.cols || ty >= forward.rows) {
        f = {nan, nan};
        continue;
      }
      const cv::Vec2f& b = backward.at<cv::Vec2f>(ty, tx);
      const float ex = f[0] + b[0], ey = f[1] + b[1];
      if (ex * ex + ey * ey > round_trip_px * round_trip_px) f = {nan, nan};
    }
  return forward;
}

}  // namespace

void StereoMotionOptions::Check() const {
  CheckInput(std::isfinite(agreement_px) && agreement_px > 0,
             "stereo-motion agreement {} px must be positive", agreement_px);
  CheckInput(std::isfinite(flow_round_trip_px) && flow_round_trip_px > 0,
             "stereo-motion flow round trip {} px must be positive", flow_round_trip_px);
}

StereoMotionResult CheckWithMotion(const ImageU8& image, const ImageF& matched_px,
                                   const ImageF& candidates_px,
                                   const std::vector<TemporalNeighbour>& neighbours,
                                   const StereoMotionOptions& options) {
  options.Check();
  const int width = image.width(), height = image.height();
  const auto same_size = [&](const auto& other) {
    return other.width() == width && other.height() == height;
  };
  CheckInput(same_size(matched_px) && same_size(candidates_px),
             "stereo-motion: the disparity maps are not the picture's size {}x{}", width, height);
  for (const TemporalNeighbour& n : neighbours)
    CheckInput(same_size(*n.image) && same_size(*n.matched_px),
               "stereo-motion: a neighbouring step is {}x{}, not {}x{}", n.image->width(),
               n.image->height(), width, height);

  // Each neighbour's match at the place each pixel moves to (NaN: not followed, or no match).
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<cv::Mat> partner(neighbours.size());
  const cv::Mat gray = Gray(image);
  for (std::size_t n = 0; n < neighbours.size(); ++n) {
    const cv::Mat flow =
        ConsistentFlow(gray, Gray(*neighbours[n].image), options.flow_round_trip_px);
    partner[n] = cv::Mat(height, width, CV_32F, cv::Scalar(nan));
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const cv::Vec2f f = flow.at<cv::Vec2f>(y, x);
        if (std::isnan(f[0])) continue;
        const float d =
            neighbours[n].matched_px->at(int(std::lround(x + f[0])), int(std::lround(y + f[1])));
        if (std::isfinite(d)) partner[n].at<float>(y, x) = d;
      }
  }

  StereoMotionResult result;
  result.disparity_px = ImageF(width, height, 1, kUnassigned);
  const float tolerance = float(options.agreement_px);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float own = matched_px.at(x, y);
      const float value = std::isfinite(own) ? own : candidates_px.at(x, y);
      if (!std::isfinite(value)) continue;
      int agree = 0, disagree = 0;
      for (const cv::Mat& p : partner) {
        const float d = p.at<float>(y, x);
        if (std::isnan(d)) continue;
        (std::abs(d - value) <= tolerance ? agree : disagree) += 1;
      }
      if (std::isfinite(own)) {
        if (disagree > 0 && agree == 0) {
          ++result.removed;
          continue;
        }
        result.disparity_px.at(x, y) = own;
        (agree > 0 ? result.confirmed : result.kept) += 1;
      } else if (agree >= std::min<int>(2, int(partner.size())) && agree > 0 && disagree == 0) {
        result.disparity_px.at(x, y) = value;
        ++result.added;
      }
    }
  return result;
}

}  // namespace rayset::video
