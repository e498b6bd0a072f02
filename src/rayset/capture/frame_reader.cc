#include "rayset/capture/frame_reader.h"

#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/opencv_media.h"

namespace rayset::capture {

FrameReader::FrameReader(const RigCamera& camera) : name_(camera.Name()) {
  if (camera.video.empty()) {
    images_ = GlobSorted(camera.images_glob, name_ + ": 'images'");
    num_frames_ = int(images_.size());
    const ImageU8 first = ReadImageRgb(images_[0]);
    width_ = first.width();
    height_ = first.height();
    return;
  }
  source_ = camera.video;
  // From the module that links videoio (core/io/opencv_media.h): only virtual members are used.
  video_.reset(LoadOpenCvMedia().open_video(source_));
  CheckInput(video_->isOpened(), "{}: cannot open the video {}", name_, source_);
  num_frames_ = int(std::lround(video_->get(cv::CAP_PROP_FRAME_COUNT)));
  width_ = int(video_->get(cv::CAP_PROP_FRAME_WIDTH));
  height_ = int(video_->get(cv::CAP_PROP_FRAME_HEIGHT));
  container_fps_ = video_->get(cv::CAP_PROP_FPS);
  CheckInput(num_frames_ > 0 && width_ > 0 && height_ > 0,
             "{}: the video {} has no frames OpenCV can decode", name_, source_);
}

FrameReader::~FrameReader() = default;
FrameReader::FrameReader(FrameReader&&) noexcept = default;
FrameReader& FrameReader::operator=(FrameReader&&) noexcept = default;

ImageU8 FrameReader::Frame(int k) {
  CheckInput(k >= 0 && k < num_frames_, "{}: frame {} is outside [0, {})", name_, k, num_frames_);
  if (!video_) {
    ImageU8 image = ReadImageRgb(images_[k]);
    CheckInput(image.width() == width_ && image.height() == height_,
               "{}: {} is {}x{} but the sequence's first image is {}x{}", name_, images_[k],
               image.width(), image.height(), width_, height_);
    return image;
  }
  if (k != next_frame_) video_->set(cv::CAP_PROP_POS_FRAMES, k);
  cv::Mat bgr;
  const bool read = video_->read(bgr);
  next_frame_ = k + 1;
  CheckInput(read && !bgr.empty(), "{}: cannot decode frame {} of {}", name_, k, source_);
  CheckInput(bgr.cols == width_ && bgr.rows == height_ && bgr.type() == CV_8UC3,
             "{}: frame {} of {} is not a {}x{} colour frame", name_, k, source_, width_, height_);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return FromMat<std::uint8_t>(rgb);
}

}  // namespace rayset::capture
