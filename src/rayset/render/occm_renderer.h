#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/raysets/occm.h"

namespace rayset::render {

struct IntermediateGeometry;

// Rendering object centred concentric mosaics (Section 4.1.3).
struct OccmRenderOptions {
  // sRGB colour of pixels that see no object.
  std::array<std::uint8_t, 3> background = {0, 0, 0};
  // The forward 1D warp joins two vertically neighbouring samples into one surface, filling the
  // pixels between them, when their depths differ by at most this many row spacings (a surface
  // up to atan(4) ≈ 76° from facing the rays); a larger step is an occlusion edge, where each
  // sample covers only its own row.
  double max_depth_slope = 4;
  // A larger step, up to this many row spacings, is joined too when the two samples' own rows
  // would leave a gap between them in the view: seen from above (below), a step whose upper
  // (lower) sample is farther shows its riser, the grazing surface between them that horizontal
  // rays sample sparsely. Beyond it the step is taken for a gap between separate parts.
  double max_riser_slope = 16;
  // The intermediate image's focal length relative to the output's larger focal length.
  double intermediate_scale = 1;
  // The largest side of the intermediate image, in pixels; a wide-angle view close to the
  // cylinder lowers the intermediate focal length to stay within it.
  int max_intermediate_size = 4096;

  // Throws InputError for a negative slope, a riser slope below the depth slope, a scale that
  // is not positive, or a size below 16.
  void Check() const;
};

// Why `center_world` cannot be an OCCM viewpoint (inside the bounding cylinder, or above or
// below its height range: Section 4.1.5), or "" when it can.
std::string OccmViewpointProblem(const raysets::OccmCylinder& cylinder, const Vec3& center_world);

// A rendered view: RGB colour and a mask, 255 where the object is seen, 0 elsewhere.
struct OccmView {
  ImageU8 color;
  ImageU8 mask;
};

// Renders an OCCM from any viewpoint outside its cylinder at heights within it, in any direction
// and with any focal length, in three steps (Fig. 4-3):
//  1. backward mapping in the horizontal direction: each column of an intermediate image, whose
//     centre of projection is the view's and whose optical axis is horizontal (towards the
//     cylinder's axis), is one vertical plane of rays, one θ; Eq. 4-3 gives its (r, α), and
//     the four stored mosaic columns around it are warped and blended bilinearly (colour and
//     coverage), so that colours and silhouettes move smoothly between mosaics and angles;
//  2. forward 1D warping within the column: the column's samples, placed in 3D by their depth,
//     are projected into the intermediate column in occlusion-compatible order (from the ends
//     of the column towards the viewer's height, so nearer points are drawn last and no
//     Z-buffer is needed), each covering the rows up to its neighbours' when they are one
//     surface, with its colour and coverage (raysets::Occm) interpolated towards theirs, and
//     at a silhouette up to its empty neighbour's centre, where the coverage reaches 0 (so the
//     mask's edge, coverage ½, falls inside the cell where its coverage puts it); then the
//     same lines' reverse column, (−r, α + π), which sees the far side, is warped behind it
//     (a depth test): a viewer above or below a row sees that side past the near side's top or
//     bottom (of two samples on one pixel the larger coverage is kept, with the front one's
//     colour);
//  3. post-warping: the rotation from the intermediate camera to the wanted one is a projective
//     map of the image plane, applied by inverse mapping, scanline by scanline.
// Columns and scanlines run in parallel (core/parallel.h). The renderer keeps its buffers
// between calls, so one renderer must not render from two threads at once.
class OccmRenderer {
 public:
  // Keeps a reference to `occm`, which must outlive the renderer. Throws InputError for invalid
  // options.
  explicit OccmRenderer(const raysets::Occm& occm, const OccmRenderOptions& options = {});

  // Throws InputError (the message of OccmViewpointProblem) for a viewpoint that is not valid.
  // `view`'s images are reused when they have the camera's size.
  void Render(const PinholeCamera& camera, OccmView* view);
  OccmView Render(const PinholeCamera& camera);

  // The intermediate image of the last Render (Fig. 4-3b: horizontal and vertical parallax,
  // before the post-warp), RGB with the background where less than half of a pixel is covered
  // (as the view's mask).
  ImageU8 IntermediateImage() const;

 private:
  template <typename DepthCode>
  void WarpColumns(const IntermediateGeometry& geometry, const DepthCode* depth_codes);
  void PostWarp(const PinholeCamera& camera, const IntermediateGeometry& geometry,
                OccmView* view) const;

  const raysets::Occm& occm_;
  OccmRenderOptions options_;
  // r_i, v_k, and the depth of one code step, chord_i / (L − 1), per mosaic.
  std::vector<double> radius_m_;
  std::vector<double> height_m_;
  std::vector<double> depth_step_m_;
  // The intermediate image, stored column by column (RGBA, A = the warped coverage).
  std::vector<std::uint32_t> intermediate_;
  int intermediate_width_ = 0;
  int intermediate_height_ = 0;
};

}  // namespace rayset::render
