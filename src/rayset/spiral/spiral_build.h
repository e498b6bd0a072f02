#pragma once

#include <vector>

#include "rayset/scene/scene.h"
#include "rayset/spiral/photo_rig.h"
#include "rayset/spiral/spiral_object.h"
#include "rayset/spiral/support_rect.h"

namespace rayset::spiral {

struct BuildOptions {
  // Spiral density k of Eq. 4-4 (the thesis: 1/16 or 1/24), in [1/256, 1/4].
  double k = 1.0 / 24;
  // Most front-facing intersections kept per layered-depth-image pixel (the thesis: 1 or 2).
  int max_layers = 4;
  // The zero-difference colour (4.2.4); negative: half the mean diffuse colour of the object,
  // per channel ("depends on the average brightness of the object's diffuse colors").
  int zero_level = -1;
  // Throws InputError for k outside [1/256, 1/4], max_layers < 1 or zero_level > 255.
  void Check() const;
};

// Creates the spiral textures of the object (4.2.4): layered depth images by ray casting along
// each rectangle's −normal, keeping front-facing hits (by the mesh's winding, oriented so that
// most first hits face the rectangle), diffuse colour the per-channel median over the photos in
// which the point is visible (ray cast towards each photo's centre); then for every spiral
// direction the view-dependent image: colour of the first hit S along the direction d from the
// four photos where S is visible with the highest d · (T_i − S) / |T_i − S| (the thesis's dot
// product with the unit vector towards each photo's centre T_i), three of them weighted by their
// excess over the fourth, minus the diffuse colour from the layered depth image whose normal is
// nearest S's normal, plus the zero-difference colour. Throws InputError when the rectangles do not
// enclose the object or there are no photos.
SpiralObject BuildSpiralObject(const scene::Scene& scene, const std::vector<SupportRect>& rects,
                               const std::vector<Photo>& photos, const BuildOptions& options);

}  // namespace rayset::spiral
