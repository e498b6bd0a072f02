#pragma once

#include "rayset/core/camera.h"
#include "rayset/raysets/light_slab.h"

namespace rayset::render {

// Where a light slab stands and how densely it samples (Levoy–Hanrahan's two planes): a square
// camera (UV) plane facing a parallel square focal (ST) plane `distance_m` in front of it. Both
// planes are parameterised in metres from their centres, u and s along the image's right, v and
// t along its down direction, so a camera on the UV plane looking along `view_direction` sees
// (s, t) as image (x, y). Samples are cell centres: n samples cover the side in n equal cells.
struct LightSlabLayout {
  // Centre of the focal plane (the built-in scene's view target).
  Vec3 focal_center = Vec3(0, 0, 0.8);
  // From the camera plane towards the focal plane; need not be unit.
  Vec3 view_direction = Vec3(0, 1, 0);
  // The world direction that appears up in the images (−t); must not be parallel to the view.
  Vec3 up = Vec3(0, 0, 1);
  // Separation of the two planes, in metres.
  double distance_m = 4;
  // Side of the square camera plane, in metres.
  double uv_size_m = 0.5;
  // Side of the square focal plane, in metres.
  double st_size_m = 3;
  // Samples per side on the camera plane (cameras) and on the focal plane (pixels per camera).
  int uv_samples = 16;
  int st_samples = 128;

  // Throws InputError for non-positive or non-finite sizes, counts below 1, or an `up` parallel
  // to the view direction.
  void Check() const;
};

// The slab of `layout`; throws InputError when the layout is invalid.
raysets::LightSlab MakeLightSlab(const LightSlabLayout& layout);

// The camera at the centre of the slab's UV plane looking at the centre of its ST plane, with
// `width` × `height` pixels and a horizontal field of view that just covers the sampled ST
// plane. Throws InputError for sizes below 1.
PinholeCamera SlabCentreCamera(const raysets::LightSlab& slab, int width, int height);

}  // namespace rayset::render
