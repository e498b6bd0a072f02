#pragma once

#include <cmath>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/render/camera_field_views.h"

namespace rayset::render {

// Dynamically reparameterised light field rendering (Isaksen, McMillan and Gortler 2000), the
// peer of 6.4.3: every output ray is the blend of the reference cameras within an aperture
// around the point where it crosses the camera surface, each sampled where the ray meets a
// chosen focal surface. Written for camera fields; a light slab is the planar case (its UV
// plane the support surface, one camera per (u, v) sample) and uses the same aperture weight.
struct DrlfOptions {
  // Depth of the focal surface from the support surface along its normal, in world units
  // (for a camera at C, the points at depth focal_depth in its view). +inf focuses at infinity:
  // with aperture 1 that is linear interpolation on the camera plane (Eq. 6-4).
  double focal_depth = 1;
  // Aperture radius in grid steps: cameras at grid offset (Δu, Δv) from the crossing weigh
  // DrlfApertureWeight(Δu, Δv, aperture); 1 blends the four nearest bilinearly (quadrilinear
  // light field rendering), larger values blend more cameras (a shallower depth of field).
  double aperture = 1;

  // Throws InputError unless focal_depth > 0 (inf allowed) and aperture > 0 and finite.
  void Check() const;
};

// The separable tent (1 − |Δu|/a)(1 − |Δv|/a), zero outside the aperture.
inline double DrlfApertureWeight(double du, double dv, double aperture) {
  const double wu = 1 - std::abs(du) / aperture, wv = 1 - std::abs(dv) / aperture;
  return wu > 0 && wv > 0 ? wu * wv : 0.0;
}

// Renders `camera` from `field`; RGB in [0, 1]. Pixels whose ray leaves the field's cell range
// or sees no camera of the aperture are black and set to 1 in `no_data` (when not null).
ImageF RenderDrlf(const CameraField& field, const PinholeCamera& camera, const DrlfOptions& options,
                  ImageU8* no_data = nullptr);

}  // namespace rayset::render
