#pragma once

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/render/camera_field_views.h"
#include "rayset/render/field_rays.h"

namespace rayset::video {

// Which pixels of a still camera can change from the rendering of one time step's field to the
// next (thesis 7.2.2, last paragraph: "only the moving parts of the scene are re-rendered").
// A wanted pixel's colour comes from the reference pixels its ray's search visits: in each
// view, the stretch of the epipolar line between the disparities of the range searched. So a
// reference pixel whose colour changed can change exactly the wanted pixels whose rays meet its
// ray within that range: its ray, between those depths, projected into the wanted camera. Those
// segments, widened by a margin for the interpolation and the matching windows, are the pixels
// to draw again; every other pixel sees only references that did not change.
struct MovedPixelOptions {
  // A reference pixel changed when a channel differs by more than this (colours in [0, 1]).
  double color_change = 2.0 / 255;
  // Pixels added on every side of each segment.
  int margin_px = 2;
  // Throws InputError for a negative threshold or margin.
  void Check() const;
};

// Non-zero where `camera`'s rendering of `after` can differ from its rendering of `before`:
// two fields of one rig at two times (the same cameras, in the same order). Throws InputError
// for fields of different layouts or sizes.
ImageU8 PixelsToRedraw(const render::CameraField& before, const render::CameraField& after,
                       const PinholeCamera& camera, const render::DisparityRange& range,
                       const MovedPixelOptions& options = {});

// The share of non-zero pixels.
double RedrawFraction(const ImageU8& redraw);

}  // namespace rayset::video
