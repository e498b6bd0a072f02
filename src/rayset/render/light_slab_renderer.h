#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rayset/core/attributes.h"
#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/edit/distortion_filter.h"
#include "rayset/raysets/light_slab.h"
#include "rayset/render/backward_rendering.h"
#include "rayset/render/drlf.h"

namespace rayset::render {

// How a light slab's samples are interpolated for a wanted ray (u, v, s, t) (3.3.1, Levoy and
// Hanrahan 1996; Gortler et al. 1996):
enum class SlabInterpolation {
  kNearest,        // the nearest sample in all four coordinates
  kBilinearSt,     // the nearest camera (u, v), bilinear on its focal plane (s, t)
  kQuadrilinear,   // bilinear in (u, v) and in (s, t): 16 samples
  kDepthCorrected  // lumigraph-style: each of the 4 nearest cameras sampled where it sees the
                   // ray's surface point, found from the stored depth (needs depth)
};

const char* ToString(SlabInterpolation interpolation);
// "nearest", "bilinear-st", "quadrilinear", "depth"; throws InputError for other names.
SlabInterpolation ParseSlabInterpolation(const std::string& name);

struct LightSlabRenderOptions {
  SlabInterpolation interpolation = SlabInterpolation::kQuadrilinear;
  // Sec. 3.4.1: a distortion filter D applied to each wanted ray's parameters before the
  // lookup; null for none. It must apply to 4D parameter points.
  edit::DistortionFilterPtr filter;
  // Colour (linear RGB) of pixels whose ray misses the slab's sampled region.
  Vec3 background_rgb = Vec3::Zero();
  // Depth-corrected only. Fixed-point steps that intersect the ray with the nearest camera's
  // depth (each step re-reads the depth where that camera sees the current estimate).
  int depth_iterations = 3;
  // Depth-corrected only: a camera's sample is used only when the surface it stores lies within
  // this share of the plane separation of the ray's surface point (it is not occluded there);
  // when no camera passes, all are used.
  double visibility_tolerance = 0.02;

  // Throws InputError for negative iterations or tolerance, or a non-finite background.
  void Check() const;
};

// Backward rendering of a sampled light slab (3.3.1): for each pixel of a wanted pinhole camera,
// the reverse mapping of Eq. 3-10 (where the pixel's ray line meets the UV and ST planes), an
// optional distortion filter, then the lookup. The attributes are repacked on construction into
// one contiguous (s, t) image per camera (u, v), colour as RGB floats and, when the store holds
// depth, each sample's surface as its distance from the UV plane; bands of rows render in
// parallel, the ray parameters computed incrementally along each row.
class LightSlabRenderer {
 public:
  // Throws InputError when `attributes` does not hold one sample per lattice sample or lacks a
  // 3-component colour channel.
  LightSlabRenderer(const raysets::LightSlab& slab, const AttributeStore& attributes);

  const raysets::LightSlab& slab() const { return slab_; }
  bool has_depth() const { return !heights_.empty(); }

  // Throws InputError for invalid options, a filter that does not apply to 4D points, or
  // depth-corrected interpolation without stored depth.
  BackwardRendering Render(const PinholeCamera& camera,
                           const LightSlabRenderOptions& options) const;

  // Dynamically reparameterised rendering (Isaksen et al. 2000; render/drlf.h): the cameras
  // within `drlf.aperture` grid steps of the ray's (u, v), weighted by DrlfApertureWeight, each
  // sampled bilinearly where it sees the ray's crossing with the focal plane at `focal_depth`
  // from the UV plane. `options` supplies the filter and the background; its interpolation is
  // not used. With the focal plane on the ST plane and aperture 1 this is quadrilinear.
  BackwardRendering RenderDrlf(const PinholeCamera& camera, const DrlfOptions& drlf,
                               const LightSlabRenderOptions& options) const;

 private:
  struct Plane {
    Vec3 origin, normal, a_dual, b_dual;
  };
  struct Axis {
    int count = 1;
    double first = 0, inv_step = 1;
    // Continuous sample index; in the sampled region when in [−½, count − ½].
    double Index(double value) const { return (value - first) * inv_step; }
  };
  // The focal point of a ray: a point, or (at_infinity) a direction.
  struct Focus {
    Vec3 point;
    bool at_infinity = false;
  };

  // The reverse mapping of Eq. 3-10 for the rays of one camera (light_slab_renderer.cc).
  class RayMapper;

  template <typename Shade>
  BackwardRendering RenderRows(const PinholeCamera& camera, const LightSlabRenderOptions& options,
                               const Shade& shade) const;
  // Blends the cameras within `aperture` grid steps of (cu, cv), each sampled where it sees
  // `focus`. With `visibility`, skips cameras whose stored surface there is farther than the
  // tolerance from the focus's height `focus_h`. Returns the weight used.
  double BlendFocused(double cu, double cv, const Focus& focus, double aperture, bool visibility,
                      double focus_h, double tolerance_h, float* rgb) const;
  // Where camera (i, j) sees `focus`, as continuous (s, t) indices; false when it cannot.
  bool ProjectToCamera(int i, int j, const Focus& focus, double* si, double* ti) const;
  float HeightNearest(int i, int j, double si, double ti) const;

  const float* CameraColors(int i, int j) const {
    return colors_.data() + 3 * (std::int64_t(j) * axes_[0].count + i) * st_pixels_;
  }

  raysets::LightSlab slab_;
  Plane uv_, st_;
  Axis axes_[4];
  std::int64_t st_pixels_ = 0;
  // The plane separation along the UV normal.
  double separation_ = 1;
  // Camera (i, j) of the UV lattice at camera_centers_[j · nu + i].
  std::vector<Vec3> camera_centers_;
  // Sample (u, v, s, t) at ((v · nu + u) · nt + t) · ns + s: RGB (plus one float of padding at
  // the end, so that each sample loads as one 4-float vector), and the height of its surface
  // above the UV plane along its normal (+inf: none).
  std::vector<float> colors_;
  std::vector<float> heights_;
};

}  // namespace rayset::render
