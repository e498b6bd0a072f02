#include "rayset/raysets/occm.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(OccmRaysetTest, SupportStartsOnTheCylinderTangentToTheCircleOfRadiusR) {
  const OccmCylinder cylinder = testing::TiltedOccmCylinder();
  const OccmRayset rayset(cylinder, {12, 40, 10});
  const Isometry3 cylinder_from_world = cylinder.world_from_cylinder.inverse();
  std::mt19937 rng(3);
  for (int n = 0; n < 300; ++n) {
    const Params u = testing::RandomParams(rayset.lattice(), &rng);
    const double r = u[0], alpha = u[1], v = u[2];
    const Ray ray = rayset.Support(u);
    const Vec3 start = cylinder_from_world * ray.origin;
    const Vec3 direction = cylinder_from_world.linear() * ray.direction;
    // On the cylinder, at height v, horizontal with θ = α − π/2 (Eq. 4-1).
    EXPECT_NEAR(std::hypot(start.x(), start.y()), cylinder.radius_m, 1e-12);
    EXPECT_NEAR(start.z(), v, 1e-12);
    EXPECT_NEAR(direction.z(), 0, 1e-12);
    EXPECT_NEAR(std::remainder(Theta(direction) - (alpha - kPi / 2), 2 * kPi), 0, 1e-12);
    // The line touches the circle of radius |r| at r (cos α, sin α) (Fig. 4-1), and enters the
    // cylinder where it starts: the tangent point lies ahead, half a chord away.
    const Vec3 tangent(r * std::cos(alpha), r * std::sin(alpha), v);
    const Ray local(start, direction);
    EXPECT_NEAR(testing::DistanceToLine(local, tangent), 0, 1e-12);
    EXPECT_NEAR((tangent - start).dot(direction), rayset.ChordLength(r) / 2, 1e-12);
  }
}

TEST(OccmRaysetTest, ReverseInvertsSupport) {
  const OccmRayset rayset(testing::TiltedOccmCylinder(), {8, 24, 6});
  testing::ExpectReverseInvertsSupport(rayset, 1e-9, 500);
}

TEST(OccmRaysetTest, ReverseGivesTheSameParametersAnywhereAlongTheLine) {
  const OccmRayset rayset(testing::TiltedOccmCylinder(), {8, 24, 6});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> shift(-3, 3);
  for (int n = 0; n < 200; ++n) {
    const Params u = testing::RandomParams(rayset.lattice(), &rng);
    const Ray ray = rayset.Support(u);
    const std::optional<Params> back = rayset.Reverse(Ray(ray.At(shift(rng)), ray.direction));
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back)[0], u[0], 1e-9);
    EXPECT_NEAR(std::remainder((*back)[1] - u[1], 2 * kPi), 0, 1e-9);
    EXPECT_NEAR((*back)[2], u[2], 1e-9);
    // The opposite direction along the same line is a different ray: α differs by π, r flips.
    const std::optional<Params> reversed = rayset.Reverse(Ray(ray.origin, -ray.direction));
    ASSERT_TRUE(reversed.has_value());
    EXPECT_NEAR((*reversed)[0], -u[0], 1e-9);
    EXPECT_NEAR(std::remainder((*reversed)[1] - u[1] - kPi, 2 * kPi), 0, 1e-9);
  }
}

TEST(OccmRaysetTest, ReverseRejectsRaysOutsideTheRayset) {
  const OccmCylinder cylinder = testing::TiltedOccmCylinder();
  const OccmRayset rayset(cylinder, {8, 24, 6});
  const Isometry3& world = cylinder.world_from_cylinder;
  const Vec3 x = world.linear() * Vec3::UnitX(), y = world.linear() * Vec3::UnitY(),
             z = world.linear() * Vec3::UnitZ();
  const Vec3 o = world.translation();
  // Not horizontal; passing beyond the rim; above the top.
  EXPECT_FALSE(rayset.Reverse(Ray(o - 2 * x, x + 0.1 * z)).has_value());
  EXPECT_FALSE(rayset.Reverse(Ray(o - 2 * x + 0.81 * y, x)).has_value());
  EXPECT_FALSE(rayset.Reverse(Ray(o - 2 * x + 0.76 * z, x)).has_value());
  EXPECT_TRUE(rayset.Reverse(Ray(o - 2 * x + 0.79 * y + 0.74 * z, x)).has_value());
}

TEST(OccmRaysetTest, JsonRoundTripAndSlabs) {
  const OccmRayset rayset(testing::TiltedOccmCylinder(), {8, 24, 6});
  const OccmRayset copy = OccmRayset::FromJson(rayset.ToJson());
  EXPECT_EQ(copy.ToJson(), rayset.ToJson());
  const OccmRayset slab = rayset.AngleSlab(5, 3);
  EXPECT_EQ(slab.lattice().size(), 8 * 3 * 6);
  EXPECT_DOUBLE_EQ(slab.lattice().axis(1).Value(0), rayset.Angle(5));
  EXPECT_EQ(OccmRayset::FromJson(slab.ToJson()).ToJson(), slab.ToJson());
  EXPECT_THROW(rayset.AngleSlab(22, 3), InputError);
  nlohmann::json bad = rayset.ToJson();
  bad.erase("radius_m");
  EXPECT_THROW(OccmRayset::FromJson(bad), InputError);
}

TEST(OccmSizeTest, KeepsTheDiameterToHeightRatio) {
  OccmCylinder tall;
  tall.radius_m = 0.25;
  tall.height_m = 1.0;
  const OccmSize size = DeriveOccmSize(tall, {});
  EXPECT_EQ(size.rows, 336);
  EXPECT_EQ(size.mosaics, 168);
  // 2πR / M = 2R / N within one angle.
  EXPECT_NEAR(size.angles, kPi * size.mosaics, 1.0);
  EXPECT_EQ(size.angles % 2, 0);

  OccmSamplingOptions options;
  options.mosaics = 50;
  const OccmSize from_mosaics = DeriveOccmSize(tall, options);
  EXPECT_EQ(from_mosaics.rows, 100);
  // The thesis's Happy Buddha configuration, given in full.
  options = {175, 336, 540};
  const OccmSize buddha = DeriveOccmSize(tall, options);
  EXPECT_EQ(buddha.mosaics, 175);
  EXPECT_EQ(buddha.rows, 336);
  EXPECT_EQ(buddha.angles, 540);
  options = {};
  options.rows = -1;
  EXPECT_THROW(DeriveOccmSize(tall, options), InputError);
}

TEST(OccmDepthTest, QuantisationFollowsEquation4_2) {
  const double chord = 2.0;
  EXPECT_EQ(QuantizeDepth(INFINITY, chord, 8), 0);
  EXPECT_EQ(QuantizeDepth(0, chord, 8), 255);
  EXPECT_EQ(QuantizeDepth(chord, chord, 8), 1);
  EXPECT_EQ(QuantizeDepth(chord / 2, chord, 8), 128);
  EXPECT_EQ(QuantizeDepth(0, chord, 16), 65535);
  EXPECT_EQ(QuantizeDepth(chord, chord, 16), 1);
  EXPECT_TRUE(std::isinf(DequantizeDepth(0, chord, 8)));
  for (double depth = 0; depth <= chord; depth += 0.01) {
    EXPECT_NEAR(DequantizeDepth(QuantizeDepth(depth, chord, 8), chord, 8), depth,
                chord / 254 / 2 + 1e-12);
    EXPECT_NEAR(DequantizeDepth(QuantizeDepth(depth, chord, 16), chord, 16), depth,
                chord / 65534 / 2 + 1e-12);
  }
}

TEST(OccmCoverageTest, FollowsTheDepthCode) {
  Occm occm(OccmRayset(testing::TiltedOccmCylinder(), {3, 4, 5}), 8);
  EXPECT_EQ(occm.coverage(1, 2, 3), 0);
  occm.set_depth_code(1, 2, 3, 40);
  EXPECT_EQ(occm.coverage(1, 2, 3), 255);
  occm.set_coverage(1, 2, 3, 17);
  EXPECT_EQ(occm.coverage_column(1, 2)[3], 17);
  EXPECT_THROW(occm.set_coverage(1, 2, 3, 0), InputError);
  EXPECT_THROW(occm.set_coverage(1, 2, 4, 9), InputError);
  occm.set_depth_code(1, 2, 3, 0);
  EXPECT_EQ(occm.coverage(1, 2, 3), 0);
}

}  // namespace
}  // namespace rayset::raysets
