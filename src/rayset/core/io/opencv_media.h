#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace cv {
class VideoCapture;
}

namespace rayset {

// OpenCV's imgcodecs and videoio, reached through a module (librayset_opencv_media.so, loaded on
// first use: core/module_loader.h): with FFmpeg, GStreamer and GDAL they bring about 220 shared
// libraries. PNG and JPEG are read and written without them (image_codecs.h); these serve
// videos and the other image formats.
struct OpenCvMedia {
  // cv::imread(path, imread_flags): an empty Mat when OpenCV cannot decode the file.
  cv::Mat (*read_image)(const std::string& path, int imread_flags);
  // cv::imwrite of a BGR or grey image: false, with OpenCV's reason in *error, when it fails.
  bool (*write_image)(const std::string& path, const cv::Mat& image, std::string* error);
  // Encodes `frames` (BGR, one size) with the four-character codec `fourcc` at `fps` through
  // cv::VideoWriter: false, with the reason in *error, when the writer cannot be opened.
  bool (*write_video)(const std::string& path, const char* fourcc, double fps,
                      const std::vector<cv::Mat>& frames, std::string* error);
  // A new cv::VideoCapture of `path` through FFmpeg (never null; isOpened() says whether it
  // opened). Its members are virtual, so a caller uses and deletes it without linking videoio.
  cv::VideoCapture* (*open_video)(const std::string& path);
};

// Loads the module on the first call (thread-safe) and returns its functions. Throws Error
// naming the module when it cannot be loaded.
const OpenCvMedia& LoadOpenCvMedia();

}  // namespace rayset

// The one symbol the module exports.
extern "C" const rayset::OpenCvMedia* rayset_opencv_media();
