#include "rayset/core/camera.h"

#include <random>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset {
namespace {

Intrinsics TestIntrinsics(double k1 = 0, double k2 = 0) {
  return {
      .width = 640, .height = 480, .fx = 500, .fy = 510, .cx = 320, .cy = 240, .k1 = k1, .k2 = k2};
}

TEST(CameraTest, ProjectInvertsPixelRayWithDistortion) {
  const PinholeCamera camera(TestIntrinsics(-0.25, 0.08),
                             LookAt(Vec3(1, 2, 3), Vec3(0, 0, 0), Vec3(0, 0, 1)));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> px(0, 640), py(0, 480), depth(0.5, 20);
  for (int i = 0; i < 200; ++i) {
    const double x = px(rng), y = py(rng);
    const Ray ray = camera.PixelRay(x, y);
    Vec2 pixel;
    ASSERT_TRUE(camera.Project(ray.At(depth(rng)), &pixel));
    EXPECT_NEAR(pixel.x(), x, 1e-6);
    EXPECT_NEAR(pixel.y(), y, 1e-6);
  }
}

TEST(CameraTest, DistortionFollowsZhangsModel) {
  const PinholeCamera camera(TestIntrinsics(0.1, 0.01), Isometry3::Identity());
  const Vec2 ideal(0.3, -0.4);  // r² = 0.25
  const Vec2 distorted = camera.Distort(ideal);
  EXPECT_NEAR(distorted.x(), 0.3 * (1 + 0.1 * 0.25 + 0.01 * 0.0625), 1e-15);
  EXPECT_NEAR((camera.Undistort(distorted) - ideal).norm(), 0, 1e-12);
}

TEST(CameraTest, OpenGlConventionRoundTripsAndFlipsAxes) {
  Mat4 world_from_cam_gl = Mat4::Identity();
  world_from_cam_gl.topRightCorner<3, 1>() = Vec3(1, 2, 3);
  const Isometry3 cv = WorldFromCamCvFromGl(world_from_cam_gl);
  // The OpenGL camera looks along −z and has y up: in OpenCV terms forward is world −z and
  // the image's down direction is world −y.
  EXPECT_NEAR((cv.linear().col(2) - Vec3(0, 0, -1)).norm(), 0, 1e-12);
  EXPECT_NEAR((cv.linear().col(1) - Vec3(0, -1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((WorldFromCamGlFromCv(cv) - world_from_cam_gl).norm(), 0, 1e-12);
}

TEST(CameraTest, RejectsInvalidCameras) {
  Intrinsics bad = TestIntrinsics();
  bad.fx = 0;
  EXPECT_THROW(PinholeCamera(bad, Isometry3::Identity()), InputError);
  bad = TestIntrinsics();
  bad.width = 0;
  EXPECT_THROW(PinholeCamera(bad, Isometry3::Identity()), InputError);
  Mat4 singular = Mat4::Identity();
  singular(1, 1) = 0;
  EXPECT_THROW(WorldFromCamCvFromGl(singular), InputError);
  Mat4 mirrored = Mat4::Identity();
  mirrored(0, 0) = -1;
  EXPECT_THROW(WorldFromCamCvFromGl(mirrored), InputError);
}

TEST(CameraTest, LookAtPointsTheOpticalAxisAtTheTarget) {
  const PinholeCamera camera(TestIntrinsics(), LookAt(Vec3(4, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 1)));
  Vec2 pixel;
  double depth = 0;
  ASSERT_TRUE(camera.Project(Vec3(0, 0, 1), &pixel, &depth));
  EXPECT_NEAR(pixel.x(), 320, 1e-9);
  EXPECT_NEAR(pixel.y(), 240, 1e-9);
  EXPECT_NEAR(depth, 4, 1e-12);
  // World up appears towards the top of the image (smaller y).
  ASSERT_TRUE(camera.Project(Vec3(0, 0, 2), &pixel));
  EXPECT_LT(pixel.y(), 240);
}

}  // namespace
}  // namespace rayset
