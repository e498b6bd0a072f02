#pragma once

#include "rayset/core/image.h"
#include "rayset/morph/field_warp.h"
#include "rayset/morph/layered_image.h"
#include "rayset/morph/morph_regions.h"
#include "rayset/morph/region_scanline.h"

namespace rayset::morph {

struct LayerMorphOptions {
  // Construction of the multi-layered images (4.3.2).
  LayeredImageOptions layers;
  // The region warps W_0 and W_1 of Eq. 4-19.
  FieldWarpOptions warp;
  // How the regions' outlines move from A to B (4.3.1).
  OutlineBlend outline = OutlineBlend::kLinear;

  void Check() const;
};

// Layer-based morphing (4.3): built once from two references and their regions (the
// multi-layered images of both), then rendered at any t ∈ [0, 1] by the algorithm of Fig. 4-19.
class LayerMorph {
 public:
  // Throws InputError when the images differ in size or the regions are invalid.
  LayerMorph(const ImageU8& a, const ImageU8& b, MorphRegions regions,
             const LayerMorphOptions& options = {});

  // Fig. 4-19: regions at t by interpolation (options.outline); per pixel h the region R_m of
  // highest priority (scanline), its layer L_n, W_0(h) and W_1(h) by the region's warps, and Eq.
  // 4-19: I(h) = I_n^0(W_0(h)) + (I_n^1(W_1(h)) − I_n^0(W_0(h))) t. Pixels in no region are
  // cross-dissolved. Throws InputError unless t ∈ [0, 1].
  ImageU8 Render(double t) const;

  // The region index (in layer order, front first) of each pixel of the frame at t.
  ImageI32 RegionsAt(double t) const;

  const LayeredImagePair& layered() const { return layered_; }
  const MorphRegions& regions() const { return regions_; }

 private:
  ImageF a_, b_;
  MorphRegions regions_;
  LayerMorphOptions options_;
  LayeredImagePair layered_;
};

}  // namespace rayset::morph
