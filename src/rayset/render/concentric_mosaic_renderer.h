#pragma once

#include <limits>
#include <vector>

#include "rayset/core/attributes.h"
#include "rayset/core/camera.h"
#include "rayset/edit/distortion_filter.h"
#include "rayset/raysets/concentric_mosaic.h"
#include "rayset/render/backward_rendering.h"

namespace rayset::render {

// Where concentric mosaics (Shum and He 1999) stand and how densely they sample: circles about
// `center` in its horizontal plane (z up), radii from −R to R (a negative radius is the
// clockwise tangent ray, Eq. 3-11's convention) spaced as in the original, R √(k/n) (thesis
// 4.1.2: evenly spaced signed squared radii from −R² to R², both ends included), one turn of
// tangent angles, and a vertical axis v = f tan φ in pixels of a slit camera with the given
// vertical field of view, sampled at cell centres.
struct ConcentricMosaicLayout {
  // Centre of the circles (a point in front of the built-in scene, at its view height).
  Vec3 center = Vec3(0, -3, 0.8);
  // Radius R of the largest circle: viewpoints within it can be rendered.
  double radius_m = 0.5;
  // Samples across [−R, R] (an odd count includes the centre's panorama, r = 0), around the
  // turn, and up the slit.
  int radial_samples = 65;
  int angular_samples = 1440;
  int vertical_samples = 240;
  // Vertical field of view of the slit, in degrees.
  double vertical_fov_deg = 50;

  // Throws InputError for non-positive sizes or counts, or a field of view outside (0, 180).
  void Check() const;
};

// The mosaic of `layout`; throws InputError when the layout is invalid.
raysets::ConcentricMosaic MakeConcentricMosaic(const ConcentricMosaicLayout& layout);

struct MosaicRenderOptions {
  // Nearest sample instead of trilinear interpolation in (r, α, v).
  bool nearest = false;
  // Shum and He's constant-depth correction of the vertical coordinate: the scene is assumed
  // this far (horizontally) from the wanted viewpoint. +inf keeps the elevation angle, the plain
  // backward lookup, whose vertical distortion grows with the viewpoint's distance from the
  // tangent point of each column's circle.
  double assumed_depth_m = std::numeric_limits<double>::infinity();
  // Colour (linear RGB) of pixels whose ray leaves the sampled region.
  Vec3 background_rgb = Vec3::Zero();
  // Sec. 3.4.1: a distortion filter D applied to each wanted ray's parameters (radial
  // parameter, α, v) before the lookup; null for none. It must apply to 3D parameter points.
  edit::DistortionFilterPtr filter;

  // Throws InputError for a non-positive assumed depth, a non-finite background, or a filter
  // that does not apply to 3D points.
  void Check() const;
};

// Backward column lookup of concentric mosaics (3.3.1): each pixel's ray lies in a vertical
// plane, tangent to the circle of signed radius r at angle α (its column of the mosaics); v
// comes from its elevation (or the constant-depth correction). The interpolation is linear in
// the mosaic's radial parameter (r, or r |r| under square-root spacing). Attributes are repacked as
// one contiguous vertical slit per (r, α).
class ConcentricMosaicRenderer {
 public:
  // Throws InputError when `attributes` does not match the lattice or lacks colour.
  ConcentricMosaicRenderer(const raysets::ConcentricMosaic& mosaic,
                           const AttributeStore& attributes);

  const raysets::ConcentricMosaic& mosaic() const { return mosaic_; }
  BackwardRendering Render(const PinholeCamera& camera, const MosaicRenderOptions& options) const;

 private:
  // The parameters (radial parameter, α, v) of the rays of row `y` of `camera`, filtered,
  // NaN for a vertical ray: 3 per pixel into `params`.
  void RowParams(const PinholeCamera& camera, int y, const MosaicRenderOptions& options,
                 double* params) const;
  // The colour of the ray with parameters `u` into `rgb`; false (untouched) where the ray
  // lies outside the mosaic.
  bool Sample(const double* u, bool nearest, float* rgb) const;

  raysets::ConcentricMosaic mosaic_;
  // Sample (r, α, v) at ((α · nr + r) · nv + v): RGB.
  std::vector<float> colors_;
};

}  // namespace rayset::render
