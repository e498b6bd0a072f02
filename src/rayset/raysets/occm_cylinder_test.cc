#include "rayset/raysets/occm_cylinder.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(BoundingCylinderTest, IsTheSmallestEnclosingCylinderAboutTheAxis) {
  // Points inside a circle of radius 2 about (1, −1), three of them on it, between z = −1 and 3,
  // with the axis along world y (so the cylinder's z is the world's y).
  std::vector<Vec3> points;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int n = 0; n < 500; ++n) {
    const double rho = 2 * std::sqrt(unit(rng)) * 0.99, angle = 2 * kPi * unit(rng);
    points.emplace_back(1 + rho * std::cos(angle), -1 + 4 * unit(rng), -1 + rho * std::sin(angle));
  }
  for (double angle : {0.3, 2.5, 4.4}) {
    points.emplace_back(1 + 2 * std::cos(angle), 0, -1 + 2 * std::sin(angle));
  }
  points.emplace_back(1, -1, -1);
  points.emplace_back(1, 3, -1);
  const OccmCylinder cylinder = BoundingCylinder(points, Vec3::UnitY(), 0);
  // OpenCV's circle is found in float; the radius is taken in double over the points.
  EXPECT_NEAR(cylinder.radius_m, 2, 1e-6);
  EXPECT_NEAR(cylinder.height_m, 4, 1e-6);
  EXPECT_NEAR((cylinder.world_from_cylinder.translation() - Vec3(1, 1, -1)).norm(), 0, 1e-6);
  EXPECT_NEAR((cylinder.world_from_cylinder.linear().col(2) - Vec3::UnitY()).norm(), 0, 1e-12);

  EXPECT_THROW(BoundingCylinder({}, Vec3::UnitZ()), InputError);
  EXPECT_THROW(BoundingCylinder({Vec3(0, 0, 0), Vec3(1, 1, 0)}, Vec3::UnitZ()), InputError);
}

}  // namespace
}  // namespace rayset::raysets
