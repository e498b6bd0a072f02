#pragma once

#include <opencv2/core.hpp>

namespace rayset::video {

// OpenCV's DIS optical flow (Kroeger et al. 2016), reached through a module
// (librayset_optical_flow.so, loaded on first use: core/module_loader.h): OpenCV's video module
// brings its dnn module and protobuf, which every command, `rayset --help` included, would
// otherwise load.
struct OpticalFlow {
  // Dense flow from `from` to `to` (8-bit grey, one size) into *flow (CV_32FC2, pixels): pixel
  // (x, y) of `from` is seen at (x, y) + flow(x, y) in `to`.
  void (*dense)(const cv::Mat& from, const cv::Mat& to, cv::Mat* flow);
};

// Loads the module on the first call (thread-safe). Throws Error when it cannot be loaded.
const OpticalFlow& LoadOpticalFlow();

}  // namespace rayset::video

// The one symbol the module exports.
extern "C" const rayset::video::OpticalFlow* rayset_optical_flow();
