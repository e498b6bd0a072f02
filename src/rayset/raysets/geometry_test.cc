#include "rayset/raysets/geometry.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::raysets {
namespace {

TEST(ParametricPlaneTest, IntersectFindsParametersOfAShearedPlane) {
  const ParametricPlane plane{Vec3(1, 2, 3), Vec3(2, 0, 0), Vec3(1, 1, 0.5)};
  const Vec3 target = plane.At(0.3, -1.7);
  const Vec3 start(5, -4, 10);
  const auto hit = plane.Intersect(start, (target - start).normalized());
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->a, 0.3, 1e-12);
  EXPECT_NEAR(hit->b, -1.7, 1e-12);
  EXPECT_NEAR(hit->lambda, (target - start).norm(), 1e-12);
}

TEST(ParametricPlaneTest, ParallelLineMissesAndDependentAxesAreRejected) {
  const ParametricPlane plane{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  EXPECT_FALSE(plane.Intersect(Vec3(0, 0, 1), Vec3(1, 1, 0)).has_value());
  const ParametricPlane flat{Vec3::Zero(), Vec3::UnitX(), Vec3(2, 0, 0)};
  EXPECT_THROW(flat.Check("test"), InputError);
}

TEST(AngleAxisTest, WrapKeepsSamplesAndPicksTheTurnOfTheAxis) {
  const LatticeAxis full{"u", 8, -std::numbers::pi, 2 * std::numbers::pi / 8, true};
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(WrapAngleToAxis(full.Value(k), full), full.Value(k), 1e-12);
    EXPECT_NEAR(WrapAngleToAxis(full.Value(k) + 4 * std::numbers::pi, full), full.Value(k), 1e-12);
  }
  // A partial axis across ±π: atan2's −3 belongs to it as 2π − 3.
  const LatticeAxis partial{"u", 11, 3.0, 0.05, false};
  EXPECT_NEAR(WrapAngleToAxis(-3.0, partial), 2 * std::numbers::pi - 3.0, 1e-12);
  EXPECT_THROW(CheckAngleAxis({"u", 8, 0, 0.5, true}, "test"), InputError);
  EXPECT_NO_THROW(CheckAngleAxis({"u", 8, 0, 0.5, false}, "test"));
}

}  // namespace
}  // namespace rayset::raysets
