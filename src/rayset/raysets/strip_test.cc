#include "rayset/raysets/strip.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "rayset/core/error.h"
#include "rayset/raysets/concentric_mosaic.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

StripImage PushBroom() {
  return StripImage(std::make_shared<LinearStripPath>(Vec3(0, 0, 1), Vec3(0.2, 0.05, 0),
                                                      Vec3(0.1, 1, -0.2), Vec3(0, 0.1, 0.5)),
                    Lattice({{"u", 20, -5, 0.5}, {"v", 9, -2, 0.5}}));
}

StripImage OutwardCircle() {
  return StripImage(
      std::make_shared<CircularStripPath>(Vec3(1, 1, 0), 2.0, Vec3(1, 0.2, 0), Vec3(0, 0, 0.3)),
      Lattice({{"u", 32, 0, 2 * kPi / 32, true}, {"v", 7, -3, 1}}));
}

TEST(StripImageTest, LinearSupportFollowsEquation39) {
  const StripImage image = PushBroom();
  image.ForEachSample([&](std::int64_t, const Params& u, const Ray& ray) {
    EXPECT_LT((ray.origin - (Vec3(0, 0, 1) + u[0] * Vec3(0.2, 0.05, 0))).norm(), 1e-12);
    const Vec3 expected = (Vec3(0.1, 1, -0.2) + u[1] * Vec3(0, 0.1, 0.5)).normalized();
    EXPECT_LT((ray.direction - expected).norm(), 1e-12);
  });
}

TEST(StripImageTest, CircularPathTurnsItsCamera) {
  const StripImage image = OutwardCircle();
  image.ForEachSample([&](std::int64_t, const Params& u, const Ray& ray) {
    const Vec3 radial(std::cos(u[0]), std::sin(u[0]), 0), tangent(-radial.y(), radial.x(), 0);
    EXPECT_LT((ray.origin - (Vec3(1, 1, 0) + 2 * radial)).norm(), 1e-12);
    const Vec3 expected = (radial + 0.2 * tangent + u[1] * Vec3(0, 0, 0.3)).normalized();
    EXPECT_LT((ray.direction - expected).norm(), 1e-12);
  });
}

TEST(StripImageTest, ReverseBySearchInvertsSupport) {
  testing::ExpectReverseInvertsSupport(PushBroom(), 1e-8);
  testing::ExpectReverseInvertsSupport(OutwardCircle(), 1e-8);
}

TEST(StripImageTest, TangentCircleIsOneConcentricMosaicAndReversesInHorizontalRows) {
  // A camera on a circle looking along its tangent samples the mosaic circle of that radius.
  const double radius = 0.75, focal = 2;
  const Vec3 center(0, 1, -1);
  const StripImage strip(
      std::make_shared<CircularStripPath>(center, radius, Vec3(0, focal, 0), Vec3::UnitZ()),
      Lattice({{"u", 24, 0, 2 * kPi / 24, true}, {"v", 5, -2, 1}}));
  const ConcentricMosaic mosaic(
      center, focal,
      Lattice({{"r", 1, radius, 1}, {"alpha", 24, 0, 2 * kPi / 24, true}, {"v", 5, -2, 1}}));
  strip.ForEachSample([&](std::int64_t, const Params& u, const Ray& ray) {
    Params m(3);
    m << radius, u[0], u[1];
    testing::ExpectSameRay(mosaic.Support(m), ray, 1e-12);
  });
  // Row v = 0 holds horizontal tangents, where the distance to the path has a double root.
  testing::ExpectReverseInvertsSupport(strip, 1e-6);
}

TEST(StripImageTest, RaysOffThePathOrOutOfTheFanHaveNoParameters) {
  const StripImage image = PushBroom();
  Params u(2);
  u << 1.25, 0.5;
  const Ray ray = image.Support(u);
  const auto moved = image.Reverse(Ray(ray.At(3.0), ray.direction));
  ASSERT_TRUE(moved.has_value());
  EXPECT_NEAR((*moved - u).norm(), 0, 1e-8);
  // Shifted off the path (along the strip plane's normal), or turned out of the strip's fan.
  const Vec3 normal = Vec3(0.1, 1, -0.2).cross(Vec3(0, 0.1, 0.5)).normalized();
  EXPECT_FALSE(image.Reverse(Ray(ray.origin + 0.05 * normal, ray.direction)).has_value());
  EXPECT_FALSE(image.Reverse(Ray(ray.origin, ray.direction + 0.05 * normal)).has_value());
  EXPECT_FALSE(image.Reverse(Ray(ray.origin, -ray.direction)).has_value());
}

TEST(StripImageTest, RejectsDegeneratePaths) {
  EXPECT_THROW(LinearStripPath(Vec3::Zero(), Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ()),
               InputError);
  EXPECT_THROW(LinearStripPath(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitX(), Vec3(2, 0, 0)),
               InputError);
  EXPECT_THROW(CircularStripPath(Vec3::Zero(), -1, Vec3::UnitX(), Vec3::UnitZ()), InputError);
}

}  // namespace
}  // namespace rayset::raysets
