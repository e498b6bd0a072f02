#pragma once

#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/render/light_slab_renderer.h"

namespace rayset::render {

// One picture of Fig. 3-12: a label and the rendering (linear RGB).
struct GalleryTile {
  std::string label;
  ImageF color;
};

// The filters of Fig. 3-12 (b)–(f) with their default parameters: random, wide-angle,
// ripple-h, ripple-v, ripple-circular.
std::vector<std::string> DefaultGalleryFilters();

// Fig. 3-12: `camera` rendered from `renderer` without a filter, then under each filter spec
// (edit/filter_spec.h syntax, defaults from the slab's lattice) in order; `base` gives the
// interpolation and background (its filter is replaced). Throws InputError for a bad spec or a
// camera that sees nothing of the slab.
std::vector<GalleryTile> RenderFilterGallery(
    const LightSlabRenderer& renderer, const PinholeCamera& camera,
    const std::vector<std::string>& filter_specs = DefaultGalleryFilters(),
    const LightSlabRenderOptions& base = {});

// The tiles side by side, `columns` per row with a small gap, each labelled in its corner;
// 8-bit sRGB. Tiles must share one size; throws InputError otherwise or when there are none.
ImageU8 ComposeGallery(const std::vector<GalleryTile>& tiles, int columns = 3);

}  // namespace rayset::render
