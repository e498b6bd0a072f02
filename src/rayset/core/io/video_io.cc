#include "rayset/core/io/video_io.h"

#include <cmath>
#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/core/io/atomic_file.h"
#include "rayset/core/io/opencv_media.h"

namespace rayset {
namespace {

// BGR for OpenCV's writer, padded to even sizes.
std::vector<cv::Mat> WriterFrames(const std::vector<ImageU8>& frames) {
  std::vector<cv::Mat> bgr(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    cv::cvtColor(ToMat(frames[k]), bgr[k], cv::COLOR_RGB2BGR);
    cv::copyMakeBorder(bgr[k], bgr[k], 0, bgr[k].rows % 2, 0, bgr[k].cols % 2,
                       cv::BORDER_REPLICATE);
  }
  return bgr;
}

}  // namespace

std::string WriteMp4(const std::string& path, const std::vector<ImageU8>& frames, double fps) {
  CheckInput(!frames.empty(), "{}: no frames to write", path);
  CheckInput(std::isfinite(fps) && fps > 0, "{}: frame rate {} must be positive", path, fps);
  for (const ImageU8& frame : frames)
    CheckInput(frame.width() == frames[0].width() && frame.height() == frames[0].height() &&
                   frame.channels() == 3 && !frame.empty(),
               "{}: frames must be non-empty RGB images of one size ({}x{}, got {}x{}x{})", path,
               frames[0].width(), frames[0].height(), frame.width(), frame.height(),
               frame.channels());
  const OpenCvMedia& media = LoadOpenCvMedia();
  const std::vector<cv::Mat> bgr = WriterFrames(frames);
  // Written under a temporary name and renamed when whole (atomic_file.h).
  AtomicFile file(path);
  std::string h264_error, mpeg4_error;
  if (media.write_video(file.temp_path(), "avc1", fps, bgr, &h264_error)) {
    file.Commit();
    return "avc1";
  }
  if (media.write_video(file.temp_path(), "mp4v", fps, bgr, &mpeg4_error)) {
    file.Commit();
    std::fprintf(stderr,
                 "warning: %s: this OpenCV build cannot encode H.264 (%s); wrote MPEG-4 Part 2 "
                 "(mp4v), which browsers do not play\n",
                 path.c_str(), h264_error.c_str());
    return "mp4v";
  }
  throw InputError(fmt::format("{}: cannot write an MP4 ({})", path, mpeg4_error));
}

}  // namespace rayset
