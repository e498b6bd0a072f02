#pragma once

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/render/camera_field_views.h"
#include "rayset/render/field_rays.h"

namespace rayset::render {

// The plane-sweep baseline (after Collins 1996, ref. [33]): what a user would write instead of
// the thesis's searches. The scene is swept with surfaces of constant disparity D (fronto-
// parallel planes for a planar field) one pixel of disparity apart; for each output pixel and
// each D the four references of its cell are sampled where the pixel's ray meets that surface,
// their colour variance is summed over a (2r + 1)² window of output pixels, and the pixel takes
// the weighted mean (Eq. 6-4 weights) of the D with the smallest windowed variance.
struct PlaneSweepOptions {
  // r: the matching window's radius in output pixels.
  int window_radius = 2;
  // Throws InputError for a negative radius.
  void Check() const;
};

// RGB in [0, 1]; pixels outside the field's cell range are black and 1 in `no_data`.
ImageF RenderPlaneSweep(const CameraField& field, const PinholeCamera& camera,
                        const DisparityRange& range, const PlaneSweepOptions& options,
                        ImageU8* no_data = nullptr);

}  // namespace rayset::render
