#pragma once

#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/render/camera_field_views.h"
#include "rayset/render/disparity_search.h"
#include "rayset/render/drlf.h"
#include "rayset/render/plane_sweep.h"

namespace rayset::render {

// The camera field renderers of chapter 6 and their baselines.
enum class FieldMethod {
  kLinear,           // Eq. 6-4: interpolation on the camera plane (focus at infinity)
  kDrlf,             // dynamically reparameterised light field (6.4.3's peer)
  kSweep,            // plane sweep (Collins 1996), the baseline a user would write
  kColorMatching,    // 6.2, Fig. 6-3
  kDisparitySearch,  // 6.3.1, Fig. 6-9; holes where no intersection is found
  kCombined,         // 6.3.2: disparity-searching, colour-matching where it finds nothing
};

const char* ToString(FieldMethod method);
// "linear", "drlf", "sweep", "color", "disparity", "combined"; throws InputError otherwise.
FieldMethod ParseFieldMethod(const std::string& name);
// All methods, in the order above.
std::vector<FieldMethod> AllFieldMethods();
// Disparity-searching and combined need the field's disparity maps.
bool NeedsDisparities(FieldMethod method);

struct FieldRenderOptions {
  FieldMethod method = FieldMethod::kCombined;
  // The disparity range searched by colour-matching, disparity-searching and the sweep, in
  // pixels of the disparity maps (stereo disparity between horizontally adjacent cameras).
  // Negative: the range of the field's maps widened by one pixel, or [0, 64] without maps.
  double min_disparity_px = -1;
  double max_disparity_px = -1;
  DisparitySearchOptions disparity;
  PlaneSweepOptions sweep;
  DrlfOptions drlf;

  // Throws InputError for invalid fields, or a given range with min > max.
  void Check() const;
};

// The range the options resolve to for `field`.
DisparityRange ResolveDisparityRange(const CameraField& field, const FieldRenderOptions& options);

struct FieldRendering {
  // RGB, sRGB-encoded, in [0, 1].
  ImageF color;
  // 1 where disparity-searching found no intersection (Fig. 6-10's green pixels; black in
  // `color`). For the disparity-searching method only; all 0 otherwise.
  ImageU8 holes;
  // 1 where the ray leaves the field's cell range or sees none of its references: no data.
  ImageU8 no_data;
};

// Renders an arbitrary virtual pinhole camera (any position in front of or behind the support
// surface, any orientation, focal length and size) from `field`. Cost O(d · r · c) for the
// searches (6.3.3), parallel over rows. Throws InputError for invalid options, or a method
// that needs disparity maps on a field without them.
FieldRendering RenderCameraField(const CameraField& field, const PinholeCamera& camera,
                                 const FieldRenderOptions& options);

// Temporal coherence (thesis 7.2.2, last paragraph): a rendering of the same camera as
// `previous` with only the pixels where `redraw` is non-zero rendered again, the others kept —
// for a camera that has not moved, on a field whose views changed only where the rays of the
// `redraw` pixels can see it. The searches run only on rows with such a pixel. The search methods
// (color, disparity, combined) only; the others render every pixel. Throws as
// RenderCameraField, and InputError when `redraw` or `previous` is not the camera's size.
FieldRendering RenderCameraFieldWhere(const CameraField& field, const PinholeCamera& camera,
                                      const FieldRenderOptions& options, const ImageU8& redraw,
                                      const FieldRendering& previous);

// The picture of Fig. 6-10: the colour as 8-bit RGB with holes in green and no data in black.
ImageU8 FieldDebugImage(const FieldRendering& rendering);

}  // namespace rayset::render
