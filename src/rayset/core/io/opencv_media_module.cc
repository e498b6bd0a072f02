// The module behind opencv_media.h: the only code that links OpenCV's imgcodecs and videoio.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "rayset/core/io/opencv_media.h"

namespace {

cv::Mat ReadImage(const std::string& path, int imread_flags) {
  try {
    return cv::imread(path, imread_flags);
  } catch (const cv::Exception&) {
    return cv::Mat();
  }
}

bool WriteImage(const std::string& path, const cv::Mat& image, std::string* error) {
  try {
    if (cv::imwrite(path, image)) return true;
    *error = "OpenCV cannot write this file";
  } catch (const cv::Exception& e) {
    *error = e.err;
  }
  return false;
}

bool WriteVideo(const std::string& path, const char* fourcc, double fps,
                const std::vector<cv::Mat>& frames, std::string* error) {
  try {
    cv::VideoWriter writer(path,
                           cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), fps,
                           frames.front().size());
    if (!writer.isOpened()) {
      *error = std::string("OpenCV cannot open a '") + fourcc + "' writer";
      return false;
    }
    for (const cv::Mat& frame : frames) writer.write(frame);
    return true;
  } catch (const cv::Exception& e) {
    *error = e.err;
    return false;
  }
}

cv::VideoCapture* OpenVideo(const std::string& path) {
  return new cv::VideoCapture(path, cv::CAP_FFMPEG);
}

constexpr rayset::OpenCvMedia kMedia{ReadImage, WriteImage, WriteVideo, OpenVideo};

}  // namespace

extern "C" const rayset::OpenCvMedia* rayset_opencv_media() { return &kMedia; }
