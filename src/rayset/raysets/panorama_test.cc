#include "rayset/raysets/panorama.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;
const Vec3 kCenter(1, 2, 3);

CylindricalPanorama FullPanorama() {
  // 24 columns over the full turn, rows running downwards.
  return CylindricalPanorama(kCenter, 5.0,
                             Lattice({{"u", 24, -kPi, 2 * kPi / 24, true}, {"v", 9, 4, -1}}));
}

TEST(CylindricalPanoramaTest, RayPassesThroughItsPixelOnTheCylinder) {
  const CylindricalPanorama panorama = FullPanorama();
  panorama.ForEachSample([&](std::int64_t, const Params& u, const Ray& ray) {
    // Eq. 3-8's pixel (u, v) lies on the cylinder of radius f about the vertical axis through C.
    const Vec3 pixel = kCenter + Vec3(5 * std::cos(u[0]), 5 * std::sin(u[0]), u[1]);
    EXPECT_LT((ray.origin - kCenter).norm(), 1e-12);
    EXPECT_LT(testing::DistanceToLine(ray, pixel), 1e-12);
    EXPECT_GT((pixel - kCenter).dot(ray.direction), 0);
    EXPECT_NEAR(ray.phi(), std::atan2(u[1], 5.0), 1e-12);
  });
}

TEST(CylindricalPanoramaTest, ReverseInvertsSupportOverTheFullTurn) {
  testing::ExpectReverseInvertsSupport(FullPanorama(), 1e-9);
}

TEST(CylindricalPanoramaTest, PartialPanoramaAcrossMinusPiKeepsItsRange) {
  // Columns from 3.0 to 3.5 rad: atan2 reports the right half as negative angles.
  const CylindricalPanorama partial(kCenter, 2.0, Lattice({{"u", 11, 3.0, 0.05}, {"v", 5, -2, 1}}));
  testing::ExpectReverseInvertsSupport(partial, 1e-9);
  Params u(2);
  u << 3.4, 1;
  const auto back = partial.Reverse(partial.Support(u));
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR((*back)[0], 3.4, 1e-12);
}

TEST(CylindricalPanoramaTest, VerticalRaysHaveNoParameters) {
  EXPECT_FALSE(FullPanorama().Reverse(Ray(kCenter, Vec3::UnitZ())).has_value());
}

TEST(CylindricalPanoramaTest, RejectsBadFocalAndPartialPeriodicAxes) {
  const Lattice lattice({{"u", 8, 0, 2 * kPi / 8, true}, {"v", 2, 0, 1}});
  EXPECT_THROW(CylindricalPanorama(kCenter, 0.0, lattice), InputError);
  EXPECT_THROW(CylindricalPanorama(kCenter, 1.0, Lattice({{"u", 8, 0, 0.1, true}, {"v", 2, 0, 1}})),
               InputError);
}

}  // namespace
}  // namespace rayset::raysets
