#pragma once

#include <Eigen/Core>

#include "rayset/core/image.h"
#include "rayset/morph/morph_regions.h"

namespace rayset::morph {

// A two-view scene with a visibility change, drawn analytically so that any in-between view has
// an exact truth: a textured box in front of a textured background. From view A (t = 0) to view
// B (t = 1) the box moves and grows (it comes closer) while the background shifts a little (it
// is far), so part of the background is visible in one view only. View t is drawn with the box
// rectangle and the background shift interpolated linearly, each pixel the mean of
// supersampling² samples.
struct SlidingBoxSceneOptions {
  int width = 192;
  int height = 128;
  // Samples per pixel along each axis.
  int supersampling = 4;
  // The box as (x0, y0, x1, y1) in continuous pixel coordinates, in A and in B.
  Eigen::Vector4d box_a{30, 30, 78, 90};
  Eigen::Vector4d box_b{100, 24, 157.6, 96};
  // Horizontal shift of the background from A to B, in pixels.
  double background_shift_px = -10;
};

struct MorphSyntheticScene {
  SlidingBoxSceneOptions options;
  ImageU8 a;
  ImageU8 b;
  // Two layers: "box" (one region, the box's outline) and "background" (one region beyond the
  // image, moved by the background shift).
  MorphRegions regions;

  // The true view at t.
  ImageU8 RenderAt(double t) const;
  // 255 where the pixel of the view at t shows background that A or B does not show, else 0.
  ImageU8 OneViewOnlyMask(double t) const;
};

MorphSyntheticScene MakeSlidingBoxScene(const SlidingBoxSceneOptions& options = {});

}  // namespace rayset::morph
