#pragma once

#include <cstdint>

#include "rayset/core/image.h"

namespace rayset::render {

// What a backward renderer of a sampled rayset (3.3.1) returns for one wanted camera.
struct BackwardRendering {
  // Linear RGB, 3 channels.
  ImageF color;
  // Pixels whose ray has parameters inside the rayset's sampled region; the others show the
  // background. Zero means the camera sees nothing of the rayset.
  std::int64_t covered_pixels = 0;
};

}  // namespace rayset::render
