#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rayset/capture/rig.h"
#include "rayset/core/image.h"

namespace cv {
class VideoCapture;
}

namespace rayset::capture {

// The frames of one camera, read one at a time (never the whole video in memory): a video file
// through OpenCV's FFmpeg back end, or an image sequence. Reading frames in order decodes each
// once; reading out of order seeks.
class FrameReader {
 public:
  // Throws InputError naming the camera when the video cannot be opened or decoded, the image
  // glob matches nothing, or the first frame cannot be read.
  explicit FrameReader(const RigCamera& camera);
  ~FrameReader();
  FrameReader(FrameReader&&) noexcept;
  FrameReader& operator=(FrameReader&&) noexcept;

  const std::string& name() const { return name_; }
  int num_frames() const { return num_frames_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The video's frame rate as its container states it; 0 for an image sequence.
  double container_fps() const { return container_fps_; }

  // Frame k in RGB. Throws InputError when it cannot be read.
  ImageU8 Frame(int k);

 private:
  std::string name_;
  std::string source_;  // the video file, or empty for an image sequence
  std::vector<std::string> images_;
  std::unique_ptr<cv::VideoCapture> video_;
  int next_frame_ = 0;  // the frame the video's next read returns
  int num_frames_ = 0;
  int width_ = 0;
  int height_ = 0;
  double container_fps_ = 0;
};

}  // namespace rayset::capture
