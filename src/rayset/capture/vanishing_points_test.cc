#include "rayset/capture/vanishing_points.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "rayset/capture/testing.h"

namespace rayset::capture {
namespace {

TEST(VanishingPointsTest, NearestRotationOfARotationIsItself) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_LT((NearestRotation(2.5 * r) - r).norm(), 1e-12);
}

// The built-in scene's floor checker gives the two families (along and across the view) in
// every camera of a 3x3 rig turned by up to ±2°. Issue 19's target is 0.2° after the global
// rotation; this reaches 1.9° (no distortion) and 7.1° (k1 = −0.2), so the test holds 10° and
// the default (--rectify auto) takes feature matches.
TEST(VanishingPointsTest, RecoversTheRotationsOfARigFromTheFloorsLines) {
  for (const auto& [intrinsics, seed] :
       {std::pair(testing::CentredIntrinsics(320, 240, 280), 3u),
        std::pair(testing::CentredIntrinsics(320, 240, 280, -0.2), 8u)}) {
    const testing::RenderedRig rendered = testing::RenderStaticRig(3, 3, 0.1, intrinsics, 2, seed);
    std::vector<LineSegments> segments;
    for (const ImageU8& picture : rendered.pictures)
      segments.push_back(FindLineSegments(picture, intrinsics, {}));
    std::vector<Eigen::Matrix3d> scene_from_cam;
    for (const VanishingPoints& points : FindRigVanishingPoints(segments, {})) {
      ASSERT_TRUE(points.found);
      scene_from_cam.push_back(SceneFromCamera(points));
    }
    const double error =
        testing::MaxRotationErrorDeg(RigFromSceneRotations(scene_from_cam), rendered.rig_from_cam);
    std::printf("vanishing points: k1 %.2f: max error %.3f deg after the global rotation\n",
                intrinsics.k1, error);
    EXPECT_LT(error, 10);
  }
}

TEST(VanishingPointsTest, APictureWithoutLinesHasNoVanishingPoints) {
  const LineSegments none =
      FindLineSegments(ImageU8(320, 240, 3, 100), testing::CentredIntrinsics(320, 240, 280), {});
  EXPECT_TRUE(none.segments.empty());
  const std::vector<VanishingPoints> points = FindRigVanishingPoints({none, none}, {});
  EXPECT_FALSE(points[0].found);
  EXPECT_FALSE(points[1].found);
}

}  // namespace
}  // namespace rayset::capture
