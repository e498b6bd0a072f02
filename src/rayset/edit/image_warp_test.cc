#include "rayset/edit/image_warp.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/edit/light_slab_filters.h"

namespace rayset::edit {
namespace {

Params Point(double u, double v) {
  Params p(2);
  p << u, v;
  return p;
}

TEST(ImageWarpFilterTest, MatchesEquation3_12) {
  const ImageWarpFilter warp(
      [](double u, double v) { return Vec2(0.1 * u * v, std::sin(u) - 0.5 * v); });
  for (double u = -2; u <= 2; u += 0.5)
    for (double v = -1; v <= 3; v += 0.5) {
      const Params q = warp(Point(u, v));
      EXPECT_DOUBLE_EQ(q[0], u + 0.1 * u * v);
      EXPECT_DOUBLE_EQ(q[1], v + std::sin(u) - 0.5 * v);
    }
}

TEST(ImageWarpFilterTest, LeavesHigherCoordinatesAlone) {
  const ImageWarpFilter warp([](double, double) { return Vec2(1, 2); });
  Params p(3);
  p << 0, 0, 5;
  const Params q = warp(p);
  EXPECT_EQ(q[0], 1);
  EXPECT_EQ(q[1], 2);
  EXPECT_EQ(q[2], 5);
}

// A field that is affine in (u, v) is reproduced exactly by bilinear interpolation of its
// samples, between samples and off the lattice's origin and step.
TEST(ImageWarpFilterTest, SampledFieldInterpolatesBetweenSamples) {
  const LatticeAxis u_axis{"u", 9, -1.0, 0.25}, v_axis{"v", 5, 10.0, -0.5};
  const auto field_at = [](double u, double v) { return Vec2(0.3 * u - 0.2 * v + 1, 2 * v); };
  ImageF field(u_axis.count, v_axis.count, 2);
  for (int j = 0; j < v_axis.count; ++j)
    for (int i = 0; i < u_axis.count; ++i) {
      const Vec2 f = field_at(u_axis.Value(i), v_axis.Value(j));
      field.at(i, j, 0) = float(f.x());
      field.at(i, j, 1) = float(f.y());
    }
  const ImageWarpFilter warp = ImageWarpFilter::FromSampledField(field, u_axis, v_axis);
  for (double u : {-1.0, -0.4, 0.13, 1.0})
    for (double v : {10.0, 9.3, 8.1}) {
      const Params q = warp(Point(u, v));
      const Vec2 f = field_at(u, v);
      EXPECT_NEAR(q[0], u + f.x(), 1e-5);
      EXPECT_NEAR(q[1], v + f.y(), 1e-5);
    }
}

// Backward: a constant velocity (2, −1) px shows each pixel's neighbour two columns right and
// one row up; at the border the image is clamped.
TEST(RenderFilteredImageTest, ConstantVelocityShiftsTheImage) {
  ImageF image(7, 5, 3);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = float(10 * x + y + 100 * c);
  const ImageF shifted =
      RenderFilteredImage(image, ImageWarpFilter([](double, double) { return Vec2(2, -1); }));
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      for (int c = 0; c < 3; ++c)
        EXPECT_FLOAT_EQ(shifted.at(x, y, c), image.at(std::min(x + 2, 6), std::max(y - 1, 0), c))
            << x << "," << y;
  EXPECT_THROW(RenderFilteredImage(image, WideObjectAngleFilter(1)), InputError);
}

TEST(ImageWarpFilterTest, RejectsMismatchedFields) {
  const LatticeAxis u_axis{"u", 4, 0, 1}, v_axis{"v", 3, 0, 1};
  EXPECT_THROW(ImageWarpFilter::FromSampledField(ImageF(3, 3, 2), u_axis, v_axis), InputError);
  EXPECT_THROW(ImageWarpFilter::FromSampledField(ImageF(4, 3, 1), u_axis, v_axis), InputError);
  EXPECT_THROW(ImageWarpFilter(nullptr), InputError);
}

}  // namespace
}  // namespace rayset::edit
