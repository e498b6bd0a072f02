#include "rayset/raysets/perspective.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

PinholeCamera TestCamera() {
  Intrinsics k;
  k.width = 16;
  k.height = 12;
  k.fx = 20;
  k.fy = 22;
  k.cx = 8.3;
  k.cy = 5.9;
  return PinholeCamera(k, LookAt(Vec3(1, -2, 0.5), Vec3(0, 1, 0.2), Vec3::UnitZ()));
}

TEST(PerspectiveImageTest, SupportIsTheCamerasPixelRay) {
  const PinholeCamera camera = TestCamera();
  const PerspectiveImage image = PerspectiveImage::FromCamera(camera);
  EXPECT_EQ(image.lattice().size(), 16 * 12);
  image.ForEachSample([&](std::int64_t index, const Params& u, const Ray& ray) {
    const int i = int(index % 16), j = int(index / 16);
    EXPECT_DOUBLE_EQ(u[0], i + 0.5);
    EXPECT_DOUBLE_EQ(u[1], j + 0.5);
    testing::ExpectSameRay(camera.PixelRay(i + 0.5, j + 0.5), ray, 1e-12);
  });
}

TEST(PerspectiveImageTest, PointsOnARayProjectBackToItsPixel) {
  const PinholeCamera camera = TestCamera();
  const PerspectiveImage image = PerspectiveImage::FromCamera(camera);
  Params u(2);
  u << 3.25, 10.75;
  Vec2 pixel;
  ASSERT_TRUE(camera.Project(image.Support(u).At(7.0), &pixel));
  EXPECT_NEAR(pixel.x(), 3.25, 1e-9);
  EXPECT_NEAR(pixel.y(), 10.75, 1e-9);
}

TEST(PerspectiveImageTest, PrincipalPointLooksAlongTheOpticalAxis) {
  Intrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = k.fy = 100;
  k.cx = 32;
  k.cy = 24;
  const PerspectiveImage image =
      PerspectiveImage::FromCamera(PinholeCamera(k, Isometry3::Identity()));
  Params u(2);
  u << 32, 24;
  testing::ExpectSameRay(Ray(Vec3::Zero(), Vec3::UnitZ()), image.Support(u), 1e-15);
  // One focal length right of the principal point: 45° towards +x.
  u << 132, 24;
  testing::ExpectSameRay(Ray(Vec3::Zero(), Vec3(1, 0, 1)), image.Support(u), 1e-15);
}

TEST(PerspectiveImageTest, ReverseInvertsSupport) {
  const PerspectiveImage image = PerspectiveImage::FromCamera(TestCamera());
  testing::ExpectReverseInvertsSupport(image, 1e-9);
}

TEST(PerspectiveImageTest, ReverseUsesTheDirectionOnly) {
  const PerspectiveImage image = PerspectiveImage::FromCamera(TestCamera());
  Params u(2);
  u << 4.5, 7.25;
  const Ray ray = image.Support(u);
  const auto moved = image.Reverse(Ray(ray.origin + Vec3(3, 1, -2), ray.direction));
  ASSERT_TRUE(moved.has_value());
  EXPECT_NEAR((*moved - u).norm(), 0, 1e-9);
  EXPECT_FALSE(image.Reverse(Ray(ray.origin, -ray.direction)).has_value());
}

TEST(PerspectiveImageTest, RejectsDistortionAndDegenerateBases) {
  Intrinsics k = TestCamera().intrinsics();
  k.k1 = -0.2;
  EXPECT_THROW(PerspectiveImage::FromCamera(PinholeCamera(k, Isometry3::Identity())), InputError);
  EXPECT_THROW(PerspectiveImage(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), Vec3(2, 0, 0),
                                PerspectiveImage::PixelLattice(4, 4)),
               InputError);
  EXPECT_THROW(PerspectiveImage(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY(),
                                Lattice({{"s", 4, 0.5, 1}})),
               InputError);
}

TEST(PerspectiveImageTest, TaxonomyIsAPlanarSingleCentreImage) {
  const Taxonomy taxonomy = PerspectiveImage::FromCamera(TestCamera()).taxonomy();
  EXPECT_EQ(taxonomy.dimension, 2);
  EXPECT_TRUE(taxonomy.continuous);
  EXPECT_EQ(taxonomy.classes[0], "planar image");
  EXPECT_EQ(taxonomy.classes[1], "single centre of projection");
}

}  // namespace
}  // namespace rayset::raysets
