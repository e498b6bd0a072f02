#include "rayset/raysets/concentric_mosaic.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/panorama.h"
#include "rayset/raysets/strip.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;
const Vec3 kCenter(0.5, -1, 2);
constexpr double kFocal = 3;

ConcentricMosaic TestMosaic() {
  return ConcentricMosaic(
      kCenter, kFocal,
      Lattice({{"r", 5, 0, 0.25}, {"alpha", 16, 0, 2 * kPi / 16, true}, {"v", 7, -3, 1}}));
}

TEST(ConcentricMosaicTest, RaysStartOnTheirCircleAndRunAlongItsTangent) {
  const ConcentricMosaic mosaic = TestMosaic();
  mosaic.ForEachSample([&](std::int64_t, const Params& u, const Ray& ray) {
    const Vec3 radial(std::cos(u[1]), std::sin(u[1]), 0);
    EXPECT_LT((ray.origin - (kCenter + u[0] * radial)).norm(), 1e-12);
    // Horizontally along the counter-clockwise tangent; rising by atan2(v, f).
    EXPECT_NEAR(ray.direction.dot(radial), 0, 1e-12);
    EXPECT_GT(radial.cross(ray.direction).z(), 0);
    EXPECT_NEAR(ray.phi(), std::atan2(u[2], kFocal), 1e-12);
  });
}

TEST(ConcentricMosaicTest, ReverseInvertsSupport) {
  testing::ExpectReverseInvertsSupport(TestMosaic(), 1e-9);
}

TEST(ConcentricMosaicTest, ReverseIgnoresWhereAlongTheLineTheRayStarts) {
  const ConcentricMosaic mosaic = TestMosaic();
  Params u(3);
  u << 0.6, 2.0, -1.5;
  const Ray ray = mosaic.Support(u);
  const auto moved = mosaic.Reverse(Ray(ray.At(4.0), ray.direction));
  ASSERT_TRUE(moved.has_value());
  EXPECT_NEAR((*moved - u).norm(), 0, 1e-9);
  EXPECT_FALSE(mosaic.Reverse(Ray(kCenter, -Vec3::UnitZ())).has_value());
}

TEST(ConcentricMosaicTest, WithZeroRadiusItIsTheCylindricalPanorama) {
  const ConcentricMosaic mosaic = TestMosaic();
  const CylindricalPanorama panorama(
      kCenter, kFocal, Lattice({{"u", 16, kPi / 2, 2 * kPi / 16, true}, {"v", 7, -3, 1}}));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi), height(-4, 4);
  for (int n = 0; n < 100; ++n) {
    Params m(3), p(2);
    m << 0, angle(rng), height(rng);
    p << m[1] + kPi / 2, m[2];
    testing::ExpectSameRay(panorama.Support(p), mosaic.Support(m), 1e-12);
  }
}

TEST(ConcentricMosaicTest, WithFixedAngleItIsASemiParallelImage) {
  const ConcentricMosaic mosaic = TestMosaic();
  const double alpha = 0.9;
  const Vec3 radial(std::cos(alpha), std::sin(alpha), 0),
      tangent(-std::sin(alpha), std::cos(alpha), 0);
  // A strip camera moving along the radius, looking along the tangent, with vertical strips.
  const StripImage semi_parallel(
      std::make_shared<LinearStripPath>(kCenter, radial, kFocal * tangent, Vec3::UnitZ()),
      Lattice({{"r", 5, 0, 0.25}, {"v", 7, -3, 1}}));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> radius(0, 1), height(-4, 4);
  for (int n = 0; n < 100; ++n) {
    Params m(3), s(2);
    m << radius(rng), alpha, height(rng);
    s << m[0], m[2];
    const Ray ray = mosaic.Support(m);
    testing::ExpectSameRay(semi_parallel.Support(s), ray, 1e-12);
    // Strips are parallel to each other: another radius, the same v, the same direction.
    Params other = m;
    other[0] = radius(rng);
    EXPECT_LT((mosaic.Support(other).direction - ray.direction).norm(), 1e-12);
  }
}

// Shum and He's spacing: 9 evenly spaced signed squared radii w from 0 to R² = 0.64 m² are
// the circles of radius R √(k/8) (thesis 4.1.2), each ray starting on its circle.
ConcentricMosaic SquareRootMosaic() {
  return ConcentricMosaic(
      kCenter, kFocal,
      Lattice({{"r2", 9, 0, 0.64 / 8}, {"alpha", 16, 0, 2 * kPi / 16, true}, {"v", 7, -3, 1}}),
      RadialSpacing::kSquareRoot);
}

TEST(ConcentricMosaicTest, SquareRootSpacingPutsSampleKOnTheCircleOfRadiusRTimesRootKOverN) {
  const ConcentricMosaic mosaic = SquareRootMosaic();
  mosaic.ForEachSample([&](std::int64_t index, const Params& u, const Ray& ray) {
    const int k = mosaic.lattice().Unflatten(index)[0];
    const Vec3 radial(std::cos(u[1]), std::sin(u[1]), 0);
    EXPECT_LT((ray.origin - (kCenter + 0.8 * std::sqrt(k / 8.0) * radial)).norm(), 1e-12);
    EXPECT_NEAR(ray.direction.dot(radial), 0, 1e-12);
  });
  // A negative w is the clockwise tangent of the circle of radius √|w|.
  Params u(3);
  u << -0.25, 0.4, 1;
  const Ray ray = mosaic.Support(u);
  const Vec3 radial(std::cos(0.4), std::sin(0.4), 0);
  EXPECT_LT((ray.origin - (kCenter - 0.5 * radial)).norm(), 1e-12);
}

TEST(ConcentricMosaicTest, SquareRootSpacingReverseInvertsSupportWhereverTheRayStarts) {
  testing::ExpectReverseInvertsSupport(SquareRootMosaic(), 1e-9);
  const ConcentricMosaic mosaic = SquareRootMosaic();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radial(-0.64, 0.64), angle(0, 5.5), height(-4, 4);
  for (int n = 0; n < 100; ++n) {
    Params u(3);
    u << radial(rng), angle(rng), height(rng);
    const Ray ray = mosaic.Support(u);
    const auto back = mosaic.Reverse(Ray(ray.At(2.5), ray.direction));
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back - u).norm(), 0, 1e-9);
  }
}

TEST(ConcentricMosaicTest, JsonKeepsTheRadialSpacing) {
  const nlohmann::json json = SquareRootMosaic().ToJson();
  EXPECT_EQ(ConcentricMosaic::FromJson(json).radial_spacing(), RadialSpacing::kSquareRoot);
  nlohmann::json old = json;
  old.erase("radial_spacing");
  EXPECT_EQ(ConcentricMosaic::FromJson(old).radial_spacing(), RadialSpacing::kUniform);
  old["radial_spacing"] = "log";
  EXPECT_THROW(ConcentricMosaic::FromJson(old), InputError);
}

TEST(ConcentricMosaicTest, RejectsAPartialPeriodicAngle) {
  EXPECT_THROW(
      ConcentricMosaic(kCenter, kFocal,
                       Lattice({{"r", 2, 0, 1}, {"alpha", 4, 0, 1, true}, {"v", 2, 0, 1}})),
      InputError);
}

}  // namespace
}  // namespace rayset::raysets
