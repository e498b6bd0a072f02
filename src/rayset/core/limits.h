#pragma once

#include <cstdint>
#include <string>

#include "rayset/core/error.h"

namespace rayset {

// Bounds on what input may ask for. Each is checked before anything is allocated, and a value
// beyond one is bad input (InputError) whose message names the bound: a careless or hostile
// number must end in a clear error, never in an allocation without end or a crash.

// Worker threads (--threads): far beyond any machine this runs on, far below what makes the
// OpenMP runtime fail to start its team.
inline constexpr int kMaxThreads = 1024;

// Images read or made: a side and the pixels of one image (2^28 px: 1 GiB per float channel).
inline constexpr int kMaxImageSide = 1 << 16;
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 28;

// Cameras that options make (a rig's grid, one image each) and frames of a camera path or a
// video (held in memory until the video is written: 7 minutes at 24 frames a second).
inline constexpr std::int64_t kMaxCameras = std::int64_t{1} << 16;
inline constexpr int kMaxFrames = 10000;
// Frames a second of a video.
inline constexpr double kMaxFps = 1000;

// Samples of a lattice (a rayset's parameter space, which need not be held in memory): far
// beyond any real rayset, so that a corrupt or careless count is an error, not an overflow.
inline constexpr std::int64_t kMaxLatticeSamples = std::int64_t{1} << 40;
// Samples of a rayset traced into memory (8 floats each: 4 GiB at the limit).
inline constexpr std::int64_t kMaxTracedSamples = std::int64_t{1} << 27;

// Numbers of a scene description (coordinates and sizes in metres, colours, intensities) and
// camera centres: a bound on their magnitude keeps every product of the ray tracer (Embree works
// in floats) finite.
inline constexpr double kMaxSceneNumber = 1e6;

// Throws InputError unless width × height is a size within the bounds above; `what` names the
// value (a file, an option).
inline void CheckImageSize(std::int64_t width, std::int64_t height, const std::string& what) {
  CheckInput(width > 0 && height > 0, "{}: size {}x{} must be positive", what, width, height);
  CheckInput(width <= kMaxImageSide && height <= kMaxImageSide,
             "{}: size {}x{} exceeds the limit of {} px a side", what, width, height,
             kMaxImageSide);
  CheckInput(width * height <= kMaxImagePixels,
             "{}: size {}x{} exceeds the limit of {} pixels ({} Mpx)", what, width, height,
             kMaxImagePixels, kMaxImagePixels >> 20);
}

}  // namespace rayset
