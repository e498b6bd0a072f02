#include "rayset/raysets/object_image.h"

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

const Vec3 kObjectCenter(0.3, -0.2, 0.1);

ObjectImage TestImage() {
  const ParametricPlane plane{Vec3(-1, -1, 3), Vec3(0.25, 0, 0.05), Vec3(0, 0.25, 0)};
  return ObjectImage(plane, kObjectCenter, Lattice({{"u", 9, 0, 1}, {"v", 8, 0, 1}}));
}

TEST(ObjectImageTest, EveryRayStartsOnThePlaneAndPassesThroughTheObjectCentre) {
  const ObjectImage image = TestImage();
  image.ForEachSample([&](std::int64_t, const Params& u, const Ray& ray) {
    EXPECT_LT((ray.origin - image.camera_plane().At(u[0], u[1])).norm(), 1e-12);
    EXPECT_LT(testing::DistanceToLine(ray, kObjectCenter), 1e-12);
    EXPECT_GT((kObjectCenter - ray.origin).dot(ray.direction), 0);
  });
}

TEST(ObjectImageTest, ReverseInvertsSupport) {
  const ObjectImage image = TestImage();
  testing::ExpectReverseInvertsSupport(image, 1e-9);
  Params u(2);
  u << 2.7, 5.1;
  const Ray ray = image.Support(u);
  const auto beyond = image.Reverse(Ray(ray.At(10), ray.direction));
  ASSERT_TRUE(beyond.has_value());
  EXPECT_NEAR((*beyond - u).norm(), 0, 1e-9);
}

TEST(ObjectImageTest, RaysMissingTheCentreOrPointingAwayHaveNoParameters) {
  const ObjectImage image = TestImage();
  Params u(2);
  u << 4, 4;
  const Ray ray = image.Support(u);
  EXPECT_FALSE(image.Reverse(Ray(ray.origin + Vec3(0.01, 0, 0), ray.direction)).has_value());
  EXPECT_FALSE(image.Reverse(Ray(ray.origin, -ray.direction)).has_value());
}

TEST(ObjectImageTest, RejectsACentreOnThePlane) {
  const ParametricPlane plane{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  EXPECT_THROW(ObjectImage(plane, Vec3(1, 2, 0), Lattice({{"u", 2, 0, 1}, {"v", 2, 0, 1}})),
               InputError);
}

}  // namespace
}  // namespace rayset::raysets
