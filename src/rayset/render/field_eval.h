#pragma once

#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/render/camera_field_render.h"
#include "rayset/render/camera_field_views.h"

namespace rayset::render {

// A camera with its ground-truth image (a held-out view).
struct HeldOutView {
  PinholeCamera camera;
  ImageU8 truth;
  // The frame's `mask_path` image: non-zero at the pixels a masked score counts (`rayset scene
  // field` marks the purely diffuse surfaces). Empty when the frame has none.
  ImageU8 mask;
};

// Reads a CAMS.json (intrinsics default to the field's) and the image (and mask) of every
// frame. Throws InputError for a frame without `file_path`, a missing image or mask, or one whose
// size is not its camera's.
std::vector<HeldOutView> LoadHeldOutViews(const std::string& cams_path, const CameraField& field);

// The most focal depths a DRLF is scored at (each one a rendering of every held-out view).
inline constexpr int kMaxDrlfFocalLevels = 256;

struct FieldEvalOptions {
  // Options of every method (threshold, disparity range, sweep window, DRLF aperture).
  FieldRenderOptions render;
  // DRLF is scored at this many focal depths, their disparities spread evenly over the search
  // range, and the best is reported (the best-focused DRLF of 6.4.3, an oracle in its favour);
  // at most kMaxDrlfFocalLevels.
  int drlf_focal_levels = 16;
  // The methods to score; those that need disparity maps are skipped on a field without them.
  std::vector<FieldMethod> methods = AllFieldMethods();
  // Throws InputError for invalid render options or fewer than 1 focal level.
  void Check() const;
};

struct MethodScore {
  FieldMethod method = FieldMethod::kLinear;
  double psnr_db = 0;
  double ssim = 0;
  // Median render time of one view, seconds.
  double seconds = 0;
  // DRLF: the focal depth that scored best (mean over views: that of the best mean PSNR).
  double focal_depth = 0;
  // Disparity-searching: the share of pixels with no intersection found, and the PSNR over the
  // others.
  double hole_fraction = 0;
  double psnr_found_db = 0;
  // PSNR over the held-out view's mask (0 without one).
  double psnr_mask_db = 0;
  // The share of pixels with no data (the ray leaves the field or sees none of its views); in
  // FieldEvaluation::mean the largest over the views.
  double no_data_fraction = 0;
};

struct FieldEvaluation {
  // Per method, averaged over the views (PSNR: mean of the per-view dB values).
  std::vector<MethodScore> mean;
  // [view][method], in the order of `mean`.
  std::vector<std::vector<MethodScore>> per_view;
  // [view][method]: the renderings (8-bit RGB; disparity-searching as FieldDebugImage, holes
  // green).
  std::vector<std::vector<ImageU8>> images;
  // Whether the views have masks (every one does, or none).
  bool masked = false;
  // Methods skipped, with the reason.
  std::vector<std::string> skipped;
};

// Renders every held-out view with every method and scores it against its truth. What the CLI
// (`rayset field eval`) and the demo call.
FieldEvaluation EvaluateCameraField(const CameraField& field, const std::vector<HeldOutView>& views,
                                    const FieldEvalOptions& options = {});

// The evaluation as a text table, one row per method: method, PSNR, PSNR over the masks (when
// the views have them), SSIM, time, notes.
std::string FormatFieldEvaluation(const FieldEvaluation& evaluation);

// Images side by side (all of one height), `gap` black pixels apart.
ImageU8 SideBySide(const std::vector<ImageU8>& images, int gap = 4);

// Where frame `frame` of `frames` lies on a path through `keys` keyframes spread evenly: between
// key `segment` and the next, `fraction` ∈ [0, 1] of the way.
struct PathPosition {
  int segment = 0;
  double fraction = 0;
};
PathPosition PathPositionOf(int frame, int frames, int keys);

// A smooth camera path through keyframes: positions by a Catmull-Rom spline, orientations by
// spherical interpolation, intrinsics of the first key; `frames` cameras in all. Throws
// InputError for fewer than 2 keys or frames.
std::vector<PinholeCamera> InterpolateCameraPath(const std::vector<PinholeCamera>& keys,
                                                 int frames);
// A fly-through inside the field's cell range: an ellipse over the middle 80 % of the grid on
// the support surface, each camera the field's ideal camera there with `intrinsics`.
std::vector<PinholeCamera> FieldOrbitPath(const CameraField& field, int frames,
                                          const Intrinsics& intrinsics);

}  // namespace rayset::render
