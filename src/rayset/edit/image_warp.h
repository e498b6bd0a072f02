#pragma once

#include <functional>
#include <string>

#include "rayset/core/image.h"
#include "rayset/core/lattice.h"
#include "rayset/core/ray.h"
#include "rayset/edit/distortion_filter.h"

namespace rayset::edit {

// Eq. 3-12, an image warp as a distortion filter of a 2D rayset: u' = u + F_x(u, v),
// v' = v + F_y(u, v), F the warp's velocity field over the parameter plane (coordinates 0, 1).
class ImageWarpFilter final : public DistortionFilter {
 public:
  using VelocityField = std::function<Vec2(double u, double v)>;

  // Throws InputError when `velocity` is empty.
  explicit ImageWarpFilter(VelocityField velocity);

  // A field sampled on a 2D lattice: `field` has (at least) 2 channels, F_x and F_y, and pixel
  // (i, j) holds F at (u_axis.Value(i), v_axis.Value(j)); between samples it is bilinear, and
  // beyond the border it is extended. Throws InputError when the field's size does not match
  // the axes or it has fewer than 2 channels.
  static ImageWarpFilter FromSampledField(const ImageF& field, const LatticeAxis& u_axis,
                                          const LatticeAxis& v_axis);

  std::string name() const override { return "warp"; }
  int min_dimension() const override { return 2; }
  void Apply(double* points, std::int64_t count, int dimension) const override;

 private:
  VelocityField velocity_;
};

// Backward rendering of an image, a 2D rayset in continuous pixel coordinates (the centre of
// pixel (i, j) is (i + ½, j + ½)), under a distortion filter D: pixel (i, j) of the result
// shows the image at D(i + ½, j + ½), bilinear and clamped at the border. Throws InputError
// when the filter does not apply to 2D points.
ImageF RenderFilteredImage(const ImageF& image, const DistortionFilter& filter);

}  // namespace rayset::edit
