// The module behind optical_flow.h: the only code that links OpenCV's video module.
#include <opencv2/video/tracking.hpp>

#include "rayset/video/optical_flow.h"

namespace rayset::video {
namespace {

void Dense(const cv::Mat& from, const cv::Mat& to, cv::Mat* flow) {
  cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
  dis->calc(from, to, *flow);
}

constexpr OpticalFlow kOpticalFlow{Dense};

}  // namespace
}  // namespace rayset::video

extern "C" const rayset::video::OpticalFlow* rayset_optical_flow() {
  return &rayset::video::kOpticalFlow;
}
