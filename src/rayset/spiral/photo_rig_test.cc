#include "rayset/spiral/photo_rig.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/spiral/spiral_test_scene.h"

namespace rayset::spiral {
namespace {

scene::Bounds3 UnitBox() { return scene::Bounds3(Vec3(-1, -2, 0.5), Vec3(1, 0, 1.5)); }

// Every camera looks at the box's centre from `distance` away and sees the whole bounding
// sphere: its rim, seen from the centre, projects inside the image.
void ExpectFramed(const std::vector<PinholeCamera>& cameras, double distance) {
  const Vec3 centre = UnitBox().center();
  const double radius = 0.5 * UnitBox().diagonal().norm();
  for (const PinholeCamera& camera : cameras) {
    EXPECT_NEAR((camera.center() - centre).norm(), distance, 1e-9);
    EXPECT_NEAR(camera.forward().dot((centre - camera.center()).normalized()), 1, 1e-12);
    // The rim of the sphere as seen from the camera: tangent points at the half-angle.
    const double half_angle = std::asin(radius / distance);
    const Mat3 rotation = camera.world_from_cam().linear();
    for (const Vec3& side : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0)}) {
      const Vec3 ray =
          rotation * (std::cos(half_angle) * Vec3::UnitZ() + std::sin(half_angle) * side);
      Vec2 pixel;
      ASSERT_TRUE(camera.Project(camera.center() + ray, &pixel));
      EXPECT_GE(pixel.x(), 0);
      EXPECT_LE(pixel.x(), camera.width());
      EXPECT_GE(pixel.y(), 0);
      EXPECT_LE(pixel.y(), camera.height());
    }
  }
}

TEST(CamerasAround, SpreadEvenlyOverTheSphereAndFrameTheObject) {
  PhotoRigOptions options;
  options.count = 60;
  options.width = 64;
  options.height = 48;
  const std::vector<PinholeCamera> cameras = CamerasAround(UnitBox(), options);
  ASSERT_EQ(cameras.size(), 60u);
  const double radius = 0.5 * UnitBox().diagonal().norm();
  ExpectFramed(cameras, 3 * radius);
  // A Fibonacci lattice: the directions balance out, and each has a neighbour within the
  // spacing of 60 evenly spread points (about sqrt(4π / 60) rad).
  Vec3 mean = Vec3::Zero();
  for (const PinholeCamera& camera : cameras) mean += camera.forward() / 60;
  EXPECT_LT(mean.norm(), 0.02);
  for (const PinholeCamera& a : cameras) {
    double nearest = 4;
    for (const PinholeCamera& b : cameras)
      if (&a != &b) nearest = std::min(nearest, std::acos(a.forward().dot(b.forward())));
    EXPECT_LT(nearest, 1.5 * std::sqrt(4 * M_PI / 60));
  }
  options.distance_factor = 1;
  EXPECT_THROW(CamerasAround(UnitBox(), options), InputError);
}

TEST(HeldOutCameras, AreSeededAndFrameTheObject) {
  const std::vector<PinholeCamera> cameras = HeldOutCameras(UnitBox(), 8, 32);
  ASSERT_EQ(cameras.size(), 8u);
  ExpectFramed(cameras, 2.5 * 0.5 * UnitBox().diagonal().norm());
  EXPECT_EQ(HeldOutCameras(UnitBox(), 8, 32)[5].center(), cameras[5].center());
  EXPECT_NE(HeldOutCameras(UnitBox(), 8, 32, 7)[5].center(), cameras[5].center());
  EXPECT_THROW(HeldOutCameras(UnitBox(), 0, 32), InputError);
}

TEST(RenderPhotosAround, EveryPhotoSeesTheObjectAtItsCentre) {
  const scene::Scene scene = testing::MakeTestSphereScene(0);
  PhotoRigOptions options;
  options.count = 4;
  options.width = options.height = 16;
  const std::vector<Photo> photos = RenderPhotosAround(scene, options);
  ASSERT_EQ(photos.size(), 4u);
  for (const Photo& photo : photos) {
    ASSERT_EQ(photo.rgb.width(), 16);
    ASSERT_EQ(photo.rgb.channels(), 3);
    const std::uint8_t* centre = photo.rgb.pixel(8, 8);
    const std::uint8_t* corner = photo.rgb.pixel(0, 0);
    EXPECT_GT(centre[0] + centre[1] + centre[2], 30) << "the lit sphere";
    EXPECT_EQ(corner[0] + corner[1] + corner[2], 0) << "the black background";
  }
}

}  // namespace
}  // namespace rayset::spiral
