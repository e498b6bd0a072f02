#pragma once

#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/morph/morph_regions.h"
#include "rayset/morph/morph_regions_from_geometry.h"
#include "rayset/scene/scene.h"

namespace rayset::morph {

// The ray-traced evaluation scene of the morph (docs/morph.md), in metres, z up: a wall of
// fractal noise at y = 3 filling the view, a striped box (side 0.64 m, turned 35° about z) near
// the cameras at (−0.1, −0.7, 0.75) and a checkered box (0.6 × 0.6 × 1.1 m, turned −30°) behind
// it at (0.4, 1, 1), matte, lit by a sun and a point light with shadows. Camera A stands at
// x = −baseline/2 and camera B at +baseline/2 (y = −3, z = 1), both looking along +y: parallel
// views, so every scene point moves linearly in the image from A to B, the view at t is the
// camera at the interpolated position, and linear interpolation of projected outlines is exact.
// From A the near box hides the far one; from B it shows.
struct TracedMorphSceneOptions {
  int width = 320;
  int height = 240;
  // Rays per pixel along each axis; a pixel is their mean in linear light.
  int supersampling = 3;
  // Horizontal field of view, in degrees.
  double fov_deg = 50;
  // Distance between cameras A and B along x, in metres.
  double baseline_m = 0.7;

  // Throws InputError for non-positive sizes, a field of view outside (0, 180) or a baseline
  // that is not positive.
  void Check() const;
};

struct MorphTracedScene {
  TracedMorphSceneOptions options;
  scene::Scene scene;
  // The faces that camera A sees the front of (box faces, with their mid-lines as features, and
  // the wall), their corners in order.
  std::vector<ScenePolygon> polygons;
  ImageU8 a;
  ImageU8 b;
  // The polygons projected into A and B, depth-ordered (MorphRegionsFromPolygons).
  MorphRegions regions;

  // The camera of the view at t (t = 0: A, t = 1: B).
  PinholeCamera CameraAt(double t) const;
  // The true view at t, ray traced (8-bit sRGB).
  ImageU8 RenderAt(double t) const;
  // 255 where the pixel centre of the view at t sees a surface point that lies inside the frames
  // of A and B but is hidden in one of them, else 0.
  ImageU8 OneViewOnlyMask(double t) const;
};

MorphTracedScene MakeTracedMorphScene(const TracedMorphSceneOptions& options = {});

}  // namespace rayset::morph
