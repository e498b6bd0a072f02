#pragma once

#include <string>
#include <vector>

#include "rayset/capture/frame_reader.h"
#include "rayset/capture/rig.h"
#include "rayset/core/image.h"

namespace rayset::capture {

// The pictures of one camera in the order they were exposed: its frames, or for interlaced
// video its fields (two per frame, de-interlaced by ExtractField), so that picture j was taken
// at j / Rig::PictureRate() seconds on the camera's own clock. Streams: at most one decoded
// frame is held.
class PictureSequence {
 public:
  PictureSequence(const RigCamera& camera, Interlacing interlacing);

  const std::string& name() const { return frames_.name(); }
  int num_pictures() const { return frames_.num_frames() * (interlaced() ? 2 : 1); }
  int width() const { return interlaced() ? frames_.width() / 2 : frames_.width(); }
  int height() const { return interlaced() ? frames_.height() / 2 : frames_.height(); }
  int frame_width() const { return frames_.width(); }
  int frame_height() const { return frames_.height(); }
  int num_frames() const { return frames_.num_frames(); }
  double container_fps() const { return frames_.container_fps(); }
  bool interlaced() const { return interlacing_ != Interlacing::kProgressive; }

  // Picture j (RGB); progressive frames pass through untouched.
  ImageU8 Picture(int j);

 private:
  FrameReader frames_;
  Interlacing interlacing_;
  int cached_frame_ = -1;
  ImageU8 cached_;
};

// Every camera's pictures, opened and checked together: the cameras must share one frame size
// and, where the container states one, the rig's frame rate (within 0.1 %). Throws InputError
// naming the first camera that differs.
std::vector<PictureSequence> OpenRigPictures(const Rig& rig);

// The pictures every camera has: the smallest count (a rig's cameras rarely stop together).
int CommonPictureCount(const std::vector<PictureSequence>& pictures);

}  // namespace rayset::capture
