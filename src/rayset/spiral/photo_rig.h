#pragma once

#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/scene/scene.h"

namespace rayset::spiral {

// A calibrated photo of the object: its camera and its 8-bit sRGB pixels (RGB).
struct Photo {
  PinholeCamera camera;
  ImageU8 rgb;
};

// `count` photos from directions spread evenly over the whole sphere about the scene's centre
// (a Fibonacci lattice), at `distance_factor` times the radius of its bounding sphere, looking
// at the centre with a field of view that frames the object, ray traced with highlights.
struct PhotoRigOptions {
  int count = 80;
  int width = 256;
  int height = 256;
  double distance_factor = 3;
  // Throws InputError for non-positive values or a distance factor at or below 1.
  void Check() const;
};
std::vector<Photo> RenderPhotosAround(const scene::Scene& scene, const PhotoRigOptions& options);

// The cameras of RenderPhotosAround, without rendering.
std::vector<PinholeCamera> CamerasAround(const scene::Bounds3& bounds,
                                         const PhotoRigOptions& options);

// `count` cameras of `size_px` × `size_px` from random directions about the centre of `bounds`
// (normally distributed, seeded: not the photo rig's Fibonacci lattice) at 2.5 radii of its
// bounding sphere, framing it: views held out from creation, to compare with ray-traced truth.
std::vector<PinholeCamera> HeldOutCameras(const scene::Bounds3& bounds, int count, int size_px,
                                          unsigned seed = 2003);

}  // namespace rayset::spiral
