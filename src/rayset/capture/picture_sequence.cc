#include "rayset/capture/picture_sequence.h"

#include <algorithm>
#include <cmath>

#include "rayset/capture/deinterlace.h"
#include "rayset/core/error.h"

namespace rayset::capture {

PictureSequence::PictureSequence(const RigCamera& camera, Interlacing interlacing)
    : frames_(camera), interlacing_(interlacing) {}

ImageU8 PictureSequence::Picture(int j) {
  CheckInput(j >= 0 && j < num_pictures(), "{}: picture {} is outside [0, {})", name(), j,
             num_pictures());
  if (!interlaced()) return frames_.Frame(j);
  const int frame = j / 2;
  if (frame != cached_frame_) {
    cached_ = frames_.Frame(frame);
    cached_frame_ = frame;
  }
  // The first field in time is the upper one for top-first video.
  const bool first = j % 2 == 0;
  return ExtractField(cached_, first == (interlacing_ == Interlacing::kTopFirst));
}

std::vector<PictureSequence> OpenRigPictures(const Rig& rig) {
  std::vector<PictureSequence> pictures;
  pictures.reserve(rig.cameras.size());
  for (const RigCamera& camera : rig.cameras) {
    pictures.emplace_back(camera, rig.interlacing);
    const PictureSequence& p = pictures.back();
    const PictureSequence& first = pictures.front();
    CheckInput(p.frame_width() == first.frame_width() && p.frame_height() == first.frame_height(),
               "{}: {}'s frames are {}x{} but {}'s are {}x{}; a rig's cameras share one size",
               rig.path, p.name(), p.frame_width(), p.frame_height(), first.name(),
               first.frame_width(), first.frame_height());
    CheckInput(p.container_fps() == 0 || std::abs(p.container_fps() - rig.fps) <= 1e-3 * rig.fps,
               "{}: {}'s video runs at {:.4g} fps but the rig's 'fps' is {:.4g}", rig.path,
               p.name(), p.container_fps(), rig.fps);
  }
  return pictures;
}

int CommonPictureCount(const std::vector<PictureSequence>& pictures) {
  int count = pictures.empty() ? 0 : pictures[0].num_pictures();
  for (const PictureSequence& p : pictures) count = std::min(count, p.num_pictures());
  return count;
}

}  // namespace rayset::capture
