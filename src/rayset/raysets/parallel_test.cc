#include "rayset/raysets/parallel.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

ParallelImage TestImage() {
  const ParametricPlane plane{Vec3(0, 0, 2), Vec3(0.5, 0, 0), Vec3(0.1, 0.4, 0)};
  return ParallelImage(plane, 0.7, -1.1, Lattice({{"u", 9, -4, 1}, {"v", 7, -3, 1}}));
}

TEST(ParallelImageTest, SupportStartsOnThePlaneWithTheViewingDirection) {
  const ParallelImage image = TestImage();
  image.ForEachSample([&](std::int64_t, const Params& u, const Ray& ray) {
    const Vec3 expected_origin = Vec3(0, 0, 2) + u[0] * Vec3(0.5, 0, 0) + u[1] * Vec3(0.1, 0.4, 0);
    EXPECT_LT((ray.origin - expected_origin).norm(), 1e-12);
    EXPECT_NEAR(ray.theta(), 0.7, 1e-12);
    EXPECT_NEAR(ray.phi(), -1.1, 1e-12);
  });
}

TEST(ParallelImageTest, ReverseInvertsSupportAnywhereAlongTheLine) {
  const ParallelImage image = TestImage();
  testing::ExpectReverseInvertsSupport(image, 1e-9);
  Params u(2);
  u << 1.3, -2.2;
  const Ray ray = image.Support(u);
  for (double t : {-5.0, 0.5, 30.0}) {
    const auto moved = image.Reverse(Ray(ray.At(t), ray.direction));
    ASSERT_TRUE(moved.has_value());
    EXPECT_NEAR((*moved - u).norm(), 0, 1e-9);
  }
}

TEST(ParallelImageTest, OtherDirectionsHaveNoParameters) {
  const ParallelImage image = TestImage();
  Params u(2);
  u << 0, 0;
  const Ray ray = image.Support(u);
  EXPECT_FALSE(image.Reverse(Ray(ray.origin, ray.direction + Vec3(0, 0.01, 0))).has_value());
  EXPECT_FALSE(image.Reverse(Ray(ray.origin, -ray.direction)).has_value());
}

TEST(ParallelImageTest, RejectsAViewingDirectionInThePlane) {
  const ParametricPlane plane{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  EXPECT_THROW(ParallelImage(plane, 0.3, 0.0, Lattice({{"u", 2, 0, 1}, {"v", 2, 0, 1}})),
               InputError);
}

}  // namespace
}  // namespace rayset::raysets
