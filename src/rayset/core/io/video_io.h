#pragma once

#include <string>
#include <vector>

#include "rayset/core/image.h"

namespace rayset {

// Writes `frames` (8-bit RGB, all one size) as an MP4 at `fps` frames a second through OpenCV's
// writer (FFmpeg) and returns the codec used: "avc1", H.264, which browsers play; where this
// OpenCV build cannot encode H.264, "mp4v" (MPEG-4 Part 2) after a warning line on stderr that
// browsers will not play it. A frame of odd width or height gets its last column or row
// repeated (H.264 in 4:2:0 needs even sizes). Throws InputError for no frames, frames of
// different sizes, a frame rate that is not positive, or a file that cannot be written.
std::string WriteMp4(const std::string& path, const std::vector<ImageU8>& frames, double fps);

}  // namespace rayset
