#pragma once

#include <array>
#include <utility>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/spiral/ldi_surface.h"
#include "rayset/spiral/spiral_object.h"

namespace rayset::spiral {

struct SpiralRenderOptions {
  // Add the view-dependent component (the second step of 4.2.5); false renders the first step,
  // the view-independent component, alone (progressive rendering, `--vi-only`).
  bool view_dependent = true;
};

// Renders spiral textures (4.2.5). The view-independent component by backward search, image-based
// ray tracing: every viewing ray is clipped to each texture's box (the rectangle swept over its
// depth range) and walked cell by cell through the surface its layered depth image samples
// (LdiSurface: triangles between the layers of neighbouring pixels, a 2D DDA over the cells
// between pixel centres) until it crosses a triangle; the nearest hit over all textures wins, its
// diffuse colour interpolated over the triangle's layers. The view-dependent component comes from
// the texture whose rectangle the ray enters (the one that sampled the hit from this direction):
// the four spiral directions around the viewing direction (Eq. 4-14 and the table), the hit
// projected along each onto the rectangle (depth correction) and read bilinearly from that
// direction's image, weighted, added to the diffuse colour less the zero-difference colour.
class SpiralRenderer {
 public:
  explicit SpiralRenderer(const SpiralObject& object, const LdiSurfaceOptions& surface = {});

  // Renders the camera's view: `rgb` 8-bit sRGB (3 channels), `mask` 255 where the object is hit
  // and 0 elsewhere (1 channel, optional). The background is black. In parallel over rows.
  void Render(const PinholeCamera& camera, const SpiralRenderOptions& options, ImageU8* rgb,
              ImageU8* mask = nullptr) const;

 private:
  // The textures' frames and, per texture, what the backward search reads: the triangles of its
  // layers and their depth codes' range over blocks of kBlockCells × kBlockCells cells, to leap
  // over empty space.
  static constexpr int kBlockCells = 8;
  struct TextureFrame {
    Mat3 local_from_world;
    Vec3 origin;
    double width_m = 0, height_m = 0, pitch_x_m = 0, pitch_y_m = 0;
    // Metres of depth per depth code.
    double code_m = 0;
    LdiSurface surface;
    // Per layer, where it lies in the coordinate the search compares along the ray; the
    // coordinates of depths 0 and max.
    std::vector<double> layer_coordinate;
    double near = 0, far = 0;
    // Per triangle, its depth coordinate as c + a u + b v over its cell (TrianglePlane); per
    // cell, the lowest and highest coordinate of its triangles' corners.
    std::vector<std::array<double, 3>> planes;
    std::vector<std::array<float, 2>> cell_range;
    int blocks_x = 0, blocks_y = 0;
    // Lowest and highest coordinate of the triangles' corners in each block (lowest > highest:
    // none) and over all.
    std::vector<double> block_low, block_high;
    double low = 0, high = 0;
    // The deepest layer's depth below the rectangle.
    double deepest_m = 0;
    std::vector<double> scale_x, scale_y;  // R_x, R_y of every spiral sample
  };
  struct Hit {
    double t = 0;
    int texture = -1;
    // The triangle crossed, and where in its cell.
    std::uint32_t triangle = 0;
    double u = 0, v = 0;
  };
  // The first triangle along the ray (local frame of texture `index`) with t < hit->t.
  void March(int index, const Vec3& origin, const Vec3& direction, Hit* hit) const;
  // The diffuse colour at the hit: its triangle's layers' colours, interpolated linearly.
  void Diffuse(const Hit& hit, float rgb[3]) const;
  // Per texture, the camera in the texture's frame and the pixels whose rays can cross the
  // rectangle or the layers below it (the corners of that box projected, one pixel wider; every
  // pixel when a corner lies behind the camera or the lens distorts).
  struct TextureView {
    Vec3 origin;
    Mat3 local_from_cam;
    int x_lo = 0, x_hi = -1, y_lo = 0, y_hi = -1;
  };
  TextureView ViewOf(int index, const PinholeCamera& camera) const;
  // Of the textures in `order` (the viewing ray's `directions` in their frames), the first whose
  // rectangle the ray enters before meeting the hit at t: it sampled the hit from this side.
  // The most frontal one when the ray enters none.
  int SourceTexture(const std::vector<std::pair<double, int>>& order,
                    const std::vector<TextureView>& views, const std::vector<Vec3>& directions,
                    double t) const;
  // Adds the view-dependent component of texture `source` at hit point `p` seen along
  // `direction` (its local frame) to `rgb`: the four spiral directions around it, each with the
  // depth correction, less the zero-difference colour.
  void ViewDependent(int source, const Vec3& p, const Vec3& direction, float rgb[3]) const;

  const SpiralObject& object_;
  std::vector<TextureFrame> frames_;
};

// PSNR (dB, 8-bit) of `image` against `truth` over the pixels where `object_ids` (the ray tracer's
// object ids of the truth) sees an object: the measure of docs/spiral.md (ImagePsnrDb under that
// mask).
double ObjectPsnr(const ImageU8& image, const ImageU8& truth,
                  const Image<std::int32_t>& object_ids);

// A render (`rgb`, and `mask` from SpiralRenderer::Render) against the ray-traced truth (its
// colour and object ids) over the union of both object masks, where a pixel that either image
// shows as background costs its whole colour: a silhouette one pixel too wide or too narrow
// counts, as it does not over the truth's object pixels alone.
struct TruthComparison {
  double iou = 0;            // the object masks' intersection over their union
  int render_only_px = 0;    // pixels where the render shows the object and the truth background
  int truth_only_px = 0;     // and the other way round
  double union_psnr_db = 0;  // PSNR (8-bit) over the union of the masks
  double truth_psnr_db = 0;  // over the truth's object pixels (ObjectPsnr)
};
TruthComparison CompareWithTruth(const ImageU8& rgb, const ImageU8& mask, const ImageU8& truth_rgb,
                                 const Image<std::int32_t>& object_ids);

}  // namespace rayset::spiral
