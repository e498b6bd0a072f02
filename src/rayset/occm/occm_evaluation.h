#pragma once

#include <cstdint>

#include "rayset/core/camera.h"
#include "rayset/render/occm_renderer.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/scene.h"

namespace rayset::occm {

// An OCCM view against direct ray tracing of the same scene (the accuracy targets).
// The truth is scene::RenderPinhole at `supersampling`² rays per pixel: a pixel belongs to the
// object's silhouette when at least half of its rays hit the object, and its colour is the mean
// of those rays (linear, then sRGB), so neither image is compared with the other's aliasing.
struct OccmViewComparison {
  // PSNR (ImagePsnrDb) over the pixels both silhouettes hold (colours where both see the
  // object), NaN when they share none.
  double psnr_db = 0;
  // PSNR over the ray-traced silhouette, the OCCM's background where it sees nothing.
  double silhouette_psnr_db = 0;
  // Intersection over union of the silhouettes.
  double iou = 0;
  std::int64_t truth_pixels = 0;
  std::int64_t occm_pixels = 0;
  std::int64_t both_pixels = 0;
};
OccmViewComparison CompareOccmViewWithRayTracing(const scene::Scene& scene, int object_id,
                                                 const PinholeCamera& camera,
                                                 const render::OccmView& view,
                                                 const scene::ShadingOptions& shading,
                                                 int supersampling = 4);

}  // namespace rayset::occm
