#pragma once

#include <array>
#include <utility>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/spiral/spiral_object.h"

namespace rayset::spiral {

struct SpiralRenderOptions {
  // Add the view-dependent component (the second step of 4.2.5); false renders the first step,
  // the view-independent component, alone (progressive rendering, `--vi-only`).
  bool view_dependent = true;
  // A viewing ray meets a layer of a layered depth image where the layer's depth lies within the
  // depth span of the ray over the pixel, widened by this many pixel sides plus half a depth
  // code: the slack for surfaces inclined to the image plane.
  double depth_tolerance_px = 0.75;
  void Check() const;
};

// Renders spiral textures (4.2.5). The view-independent component by backward search, image-based
// ray tracing: every viewing ray is clipped to each texture's box (the rectangle swept over its
// depth range) and walked pixel by pixel through the layered depth image (a 2D DDA) until a layer
// lies within the ray's depth over that pixel; the nearest hit over all textures facing the viewer
// wins, its diffuse colour is the layer's. The view-dependent component comes from the texture
// whose rectangle the ray enters (the one that sampled the hit from this direction): the four
// spiral directions around the viewing direction (Eq. 4-14 and the table), the hit projected
// along each onto the rectangle (depth correction) and read bilinearly from that direction's image,
// weighted, added to the diffuse colour less the zero-difference colour.
class SpiralRenderer {
 public:
  explicit SpiralRenderer(const SpiralObject& object);

  // Renders the camera's view: `rgb` 8-bit sRGB (3 channels), `mask` 255 where the object is hit
  // and 0 elsewhere (1 channel, optional). The background is black. In parallel over rows.
  void Render(const PinholeCamera& camera, const SpiralRenderOptions& options, ImageU8* rgb,
              ImageU8* mask = nullptr) const;

 private:
  // The textures' frames and, per layered depth image, what the backward search reads: the
  // depth codes' range over blocks of kBlockPx × kBlockPx pixels, to leap over empty space.
  static constexpr int kBlockPx = 8;
  struct TextureFrame {
    Mat3 local_from_world;
    Vec3 origin;
    double width_m = 0, height_m = 0, pitch_x_m = 0, pitch_y_m = 0;
    // Metres of depth per depth code.
    double code_m = 0;
    int blocks_x = 0, blocks_y = 0;
    // Lowest and highest depth code of each block (lowest > highest: no layer).
    std::vector<std::uint8_t> block_low, block_high;
    std::uint8_t low = 255, high = 0;
    std::vector<double> scale_x, scale_y;  // R_x, R_y of every spiral sample
  };
  struct Hit {
    double t = 0;
    int texture = -1;
    int layer = -1;
  };
  // Per depth code of a texture, where a layer lies in the coordinate the search compares along
  // the ray, and its window widened by the depth tolerance; the coordinates of depths 0 and max.
  struct DepthWindows {
    std::array<double, 256> centre{}, low{}, high{};
    double near = 0, far = 0;
  };
  DepthWindows WindowsFor(int index, double tolerance_px) const;
  // The first layer along the ray (local frame of texture `index`) with t < hit->t.
  void March(int index, const Vec3& origin, const Vec3& direction, const DepthWindows& windows,
             Hit* hit) const;
  // The diffuse colour at hit point `p` (local frame of the hit's texture), interpolated
  // bilinearly over the neighbouring pixels' layers of the same surface (within the tolerance of
  // the search in depth): a nearest-pixel lookup would show the layered depth image's pixels.
  void Diffuse(const Hit& hit, const Vec3& p, double tolerance_px, float rgb[3]) const;
  // Per texture, the camera in the texture's frame and the pixels whose rays can cross the
  // rectangle or the layers below it (the corners of that box projected, one pixel wider; every
  // pixel when a corner lies behind the camera or the lens distorts).
  struct TextureView {
    Vec3 origin;
    Mat3 local_from_cam;
    int x_lo = 0, x_hi = -1, y_lo = 0, y_hi = -1;
  };
  TextureView ViewOf(int index, const PinholeCamera& camera, double tolerance_px) const;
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

}  // namespace rayset::spiral
