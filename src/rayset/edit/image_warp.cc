#include "rayset/edit/image_warp.h"

#include <vector>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::edit {

ImageWarpFilter::ImageWarpFilter(VelocityField velocity) : velocity_(std::move(velocity)) {
  CheckInput(bool(velocity_), "filter 'warp' needs a velocity field");
}

ImageWarpFilter ImageWarpFilter::FromSampledField(const ImageF& field, const LatticeAxis& u_axis,
                                                  const LatticeAxis& v_axis) {
  CheckInput(field.width() == u_axis.count && field.height() == v_axis.count,
             "filter 'warp': a {}x{} field does not match a {}x{} lattice", field.width(),
             field.height(), u_axis.count, v_axis.count);
  CheckInput(field.channels() >= 2, "filter 'warp': the field needs 2 channels, it has {}",
             field.channels());
  return ImageWarpFilter([field, u_axis, v_axis](double u, double v) {
    std::vector<float> value(field.channels());
    // Sample (i, j) sits at the centre (i + 0.5, j + 0.5) of pixel (i, j).
    field.SampleBilinear(u_axis.Index(u) + 0.5, v_axis.Index(v) + 0.5, value.data());
    return Vec2(value[0], value[1]);
  });
}

void ImageWarpFilter::Apply(double* points, std::int64_t count, int dimension) const {
  for (std::int64_t i = 0; i < count; ++i) {
    double* p = points + i * dimension;
    const Vec2 velocity = velocity_(p[0], p[1]);
    p[0] += velocity.x();
    p[1] += velocity.y();
  }
}

ImageF RenderFilteredImage(const ImageF& image, const DistortionFilter& filter) {
  CheckFilterDimension(filter, 2);
  ImageF result(image.width(), image.height(), image.channels());
  ParallelFor(0, image.height(), [&](std::int64_t y) {
    std::vector<double> points(2 * std::size_t(image.width()));
    for (int x = 0; x < image.width(); ++x) {
      points[2 * x] = x + 0.5;
      points[2 * x + 1] = y + 0.5;
    }
    filter.Apply(points.data(), image.width(), 2);
    for (int x = 0; x < image.width(); ++x)
      image.SampleBilinear(points[2 * x], points[2 * x + 1], result.pixel(x, int(y)));
  });
  return result;
}

}  // namespace rayset::edit
