#pragma once

#include <vector>

#include "rayset/core/image.h"
#include "rayset/morph/field_warp.h"
#include "rayset/morph/hierarchical_fit.h"
#include "rayset/morph/morph_regions.h"

namespace rayset::morph {

// Which reference image the region coordinates refer to.
enum class MorphSide { kA, kB };

struct LayeredImageOptions {
  // σ in pixels of the Gaussian that erodes the visible area into the support image (Eq. 4-18);
  // 0 leaves it binary.
  double erosion_sigma_px = 1.0;
  // The hierarchical polynomial fit filter that recovers each layer's hidden part.
  HierarchicalFitOptions fit;
  // The region warp that finds, for a layer filled from both references, where a point of one
  // reference lies in the other.
  FieldWarpOptions warp;

  // Throws InputError unless erosion_sigma_px >= 0 and the nested options are valid.
  void Check() const;
};

// A multi-layered image (4.3.2): per layer L_n its visible area T_n, its support S_n and its
// layer image I_n with the hidden part recovered. Colours are floats, as in the source image.
struct LayeredImage {
  std::vector<ImageF> visible;  // T_n, Eq. 4-17 (1 channel, 0 or 1)
  std::vector<ImageF> support;  // S_n, Eq. 4-18, raised where the other reference supplied it
  std::vector<ImageF> layers;   // I_n
};

// T_n of every layer in the coordinates of one reference (Eq. 4-17): 1 where a pixel centre lies
// in the support area A_n (Eq. 4-16) and in no A_i of a layer in front, else 0.
std::vector<ImageF> VisibleAreas(const MorphRegions& regions, MorphSide side, int width,
                                 int height);

// Eq. 4-18: S_n = 0 where T_n = 0, else the Gaussian-weighted sum of T_n around the pixel, so the
// confidence falls near the layer's boundary. Beyond the image border T_n is extended.
ImageF ErodeSupport(const ImageF& visible, double sigma_px);

// Builds the multi-layered images of both references. For a layer that fills from both
// (MorphLayer::fill_from_both), a pixel of A's layer takes B's colour where its region warp
// W_{A→B} lands on a part of the layer that B shows with higher support (and vice versa); the
// hierarchical polynomial fit then fills the rest. Throws InputError when the sizes differ.
struct LayeredImagePair {
  LayeredImage a;
  LayeredImage b;
};
LayeredImagePair BuildLayeredImages(const ImageF& image_a, const ImageF& image_b,
                                    const MorphRegions& regions,
                                    const LayeredImageOptions& options = {});

// Morph colours: 8-bit values scaled to [0, 1] and back (rounded). The morph interpolates the
// stored values, as the thesis does, without decoding sRGB.
ImageF UnitFloatFromU8(const ImageU8& image);
ImageU8 U8FromUnitFloat(const ImageF& image);

}  // namespace rayset::morph
