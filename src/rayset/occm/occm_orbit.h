#pragma once

#include <vector>

#include "rayset/core/camera.h"
#include "rayset/raysets/occm.h"

namespace rayset::occm {

// A turn-around path: `frames` cameras evenly spaced on a circle about the cylinder's axis,
// `distance_radii` radii from it, at `height_fraction` of the half height above mid-height
// (within ±1), looking at the axis at the same height with image-up along the axis, and a focal
// length that makes the cylinder's height at the axis fill `fill` of the image height.
struct OrbitOptions {
  int frames = 90;
  int width_px = 640;
  int height_px = 480;
  double distance_radii = 3;
  double height_fraction = 0.3;
  double fill = 0.9;
  // Throws InputError for out-of-range values.
  void Check() const;
};
std::vector<PinholeCamera> OrbitCameras(const raysets::OccmCylinder& cylinder,
                                        const OrbitOptions& options);

}  // namespace rayset::occm
