#include "rayset/capture/rectified_view.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace rayset::capture {
namespace {

Intrinsics Source() {
  Intrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = 60;
  k.fy = 62;
  k.cx = 31.3;
  k.cy = 24.6;
  return k;
}

ImageU8 Pattern(int w, int h) {
  ImageU8 image(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = std::uint8_t((x * 7 + y * 13 + c * 50) % 256);
  return image;
}

TEST(RectifiedViewTest, RectifiedIntrinsicsAreSquareCentredAndUndistorted) {
  Intrinsics a = Source(), b = Source();
  b.fx = 70;
  b.k1 = -0.3;
  const Intrinsics r = RectifiedIntrinsics({a, b});
  EXPECT_DOUBLE_EQ(r.fx, (60 + 62 + 70 + 62) / 4.0);
  EXPECT_DOUBLE_EQ(r.fy, r.fx);
  EXPECT_DOUBLE_EQ(r.cx, 32);
  EXPECT_DOUBLE_EQ(r.cy, 24);
  EXPECT_FALSE(r.has_distortion());
}

TEST(RectifiedViewTest, IdentityIsAPassThrough) {
  const ImageU8 picture = Pattern(64, 48);
  const RectificationMap map(Source(), Eigen::Matrix3d::Identity(), Source());
  const ImageU8 out = map.Apply(picture);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(map.valid().at(x, y), 255);
      for (int c = 0; c < 3; ++c) ASSERT_EQ(out.at(x, y, c), picture.at(x, y, c));
    }
}

// A rectified pixel's ray in the rig frame, projected by the turned, distorted camera
// (PinholeCamera::Project), is where the map samples.
TEST(RectifiedViewTest, MapsThroughTheRotationAndTheDistortion) {
  Intrinsics source = Source();
  source.k1 = -0.25;
  source.k2 = 0.1;
  const Eigen::Matrix3d rig_from_cam =
      (Eigen::AngleAxisd(0.03, Vec3::UnitY()) * Eigen::AngleAxisd(-0.02, Vec3::UnitX()))
          .toRotationMatrix();
  const Intrinsics rectified = RectifiedIntrinsics({source});
  const RectificationMap map(source, rig_from_cam, rectified);
  Isometry3 rig_from_cam_pose = Isometry3::Identity();
  rig_from_cam_pose.linear() = rig_from_cam;
  const PinholeCamera camera(source, rig_from_cam_pose);
  int checked = 0;
  for (int y = 0; y < 48; y += 5)
    for (int x = 0; x < 64; x += 5) {
      const Vec3 ray((x + 0.5 - rectified.cx) / rectified.fx,
                     (y + 0.5 - rectified.cy) / rectified.fy, 1);
      Vec2 expected;
      ASSERT_TRUE(camera.Project(ray, &expected));
      const bool inside =
          expected.x() >= 0 && expected.y() >= 0 && expected.x() <= 64 && expected.y() <= 48;
      EXPECT_EQ(map.valid().at(x, y) == 255, inside) << x << "," << y;
      if (!inside || expected.x() < 0.5 || expected.y() < 0.5 || expected.x() > 63.5 ||
          expected.y() > 47.5)
        continue;
      EXPECT_NEAR((map.SourcePixel(x, y) - expected).norm(), 0, 1e-3) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 60);
}

TEST(RectifiedViewTest, PixelsFromOutsideTheCameraAreGreenNoData) {
  const Eigen::Matrix3d rig_from_cam = Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();
  const RectificationMap map(Source(), rig_from_cam, Source());
  const ImageU8 out = map.Apply(Pattern(64, 48));
  // Turned 17° to the right, the camera misses the rig's view on its left.
  EXPECT_EQ(map.valid().at(0, 24), 0);
  EXPECT_EQ(out.at(0, 24, 0), kNoDataRgb[0]);
  EXPECT_EQ(out.at(0, 24, 1), kNoDataRgb[1]);
  EXPECT_EQ(out.at(0, 24, 2), kNoDataRgb[2]);
  EXPECT_EQ(map.valid().at(63, 24), 255);
}

}  // namespace
}  // namespace rayset::capture
