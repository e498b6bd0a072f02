#include "rayset/scene/synthetic_rig.h"

#include <cmath>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/default_scene.h"

namespace rayset::scene {
namespace {

SyntheticRigOptions SmallRig() {
  SyntheticRigOptions options;
  options.cols = 3;
  options.rows = 2;
  options.spacing_x_m = 0.12;
  options.spacing_y_m = 0.09;
  options.width = 64;
  options.height = 48;
  options.fps = 25;
  options.max_offset_s = 0.5;
  options.seed = 11;
  return options;
}

SceneSetup MovingScene() {
  DefaultSceneOptions options;
  options.moving = true;
  options.include_bunny = false;
  return MakeDefaultScene(options);
}

double MaxDifference(const ImageF& a, const ImageF& b, int first_row = 0, int row_step = 1) {
  double worst = 0;
  for (int y = first_row; y < a.height(); y += row_step)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, double(std::abs(a.at(x, y, c) - b.at(x, y, c))));
  return worst;
}

TEST(SyntheticRigTest, CamerasSitOnTheGridOfTheRigFrameTurnedByTheirRotations) {
  const SyntheticRigOptions options = SmallRig();
  const SyntheticRig rig = MakeSyntheticRig(options);
  ASSERT_EQ(rig.cameras.size(), 6u);
  // Appendix B's camcorder scaled from 640 × 480 to 64 × 48.
  EXPECT_NEAR(rig.intrinsics.fx, 79.658, 1e-12);
  EXPECT_NEAR(rig.intrinsics.fy, 81.223, 1e-12);
  EXPECT_NEAR(rig.intrinsics.cx, 32.126, 1e-12);
  EXPECT_EQ(rig.intrinsics.k1, kAppendixBK1);
  // The grid's centre faces the target from `distance` along −y.
  const Vec3 middle = rig.world_from_rig * Vec3(0.12, -0.045, 0);
  EXPECT_LT((middle - (options.target - 4 * Vec3::UnitY())).norm(), 1e-12);
  for (const SyntheticRigCamera& camera : rig.cameras) {
    const auto [c, r] = camera.grid;
    // DESIGN.md: camera (c, r) at (c · sx, −r · sy, 0) in the rig frame (y up, z backward).
    const Vec3 center_rig(c * 0.12, -r * 0.09, 0);
    EXPECT_LT((camera.camera.center() - rig.world_from_rig * center_rig).norm(), 1e-12);
    const double angle_deg =
        Eigen::AngleAxisd(camera.rig_from_cam).angle() * 180 / std::numbers::pi;
    EXPECT_LE(angle_deg, options.max_rotation_deg + 1e-9);
    // A world point seen through the camera lands where the truth says: into the rig frame,
    // its OpenCV axes (y down, z forward), the camera's turn undone, then projected.
    const Vec3 point_world(0.4, 3, 1.1);
    const Vec3 rig_gl = rig.world_from_rig.inverse(Eigen::Isometry) * point_world - center_rig;
    const Vec3 cam = camera.rig_from_cam.transpose() * Vec3(rig_gl.x(), -rig_gl.y(), -rig_gl.z());
    const Vec2 ideal(cam.x() / cam.z(), cam.y() / cam.z());
    const double r2 = ideal.squaredNorm(), factor = 1 + kAppendixBK1 * r2 + kAppendixBK2 * r2 * r2;
    const Vec2 expected(rig.intrinsics.fx * ideal.x() * factor + rig.intrinsics.cx,
                        rig.intrinsics.fy * ideal.y() * factor + rig.intrinsics.cy);
    Vec2 pixel;
    ASSERT_TRUE(camera.camera.Project(point_world, &pixel));
    EXPECT_LT((pixel - expected).norm(), 1e-9);
  }
}

TEST(SyntheticRigTest, OffsetsAverageZeroAndTheSeedFixesThem) {
  const SyntheticRig rig = MakeSyntheticRig(SmallRig());
  double sum = 0, spread = 0;
  for (const SyntheticRigCamera& camera : rig.cameras) {
    sum += camera.offset_s;
    spread = std::max(spread, std::abs(camera.offset_s));
    EXPECT_LE(std::abs(camera.offset_s), 2 * 0.5);
  }
  EXPECT_NEAR(sum, 0, 1e-12);
  EXPECT_GT(spread, 0.1);
  const SyntheticRig again = MakeSyntheticRig(SmallRig());
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    EXPECT_EQ(rig.cameras[i].offset_s, again.cameras[i].offset_s);
    EXPECT_TRUE(rig.cameras[i].rig_from_cam == again.cameras[i].rig_from_cam);
  }
  EXPECT_DOUBLE_EQ(rig.FrameTime(4, 7), 7 / 25.0 + rig.cameras[4].offset_s);
}

TEST(SyntheticRigTest, FrameKIsTheSceneAtKOverFpsPlusTheOffset) {
  SceneSetup setup = MovingScene();
  const SyntheticRig rig = MakeSyntheticRig(SmallRig());
  const ShadingOptions shading;
  for (const int camera : {0, 5}) {
    const int frame = 9;
    const ImageF recorded = RenderRigFrame(&setup.scene, rig, camera, frame, shading, 1);
    setup.scene.SetTime(frame / 25.0 + rig.cameras[camera].offset_s);
    const ImageF direct = RenderPinhole(setup.scene, rig.cameras[camera].camera, shading).color;
    EXPECT_EQ(MaxDifference(recorded, direct), 0) << camera;
    // A frame later the scene has moved: the comparison can tell times apart.
    setup.scene.SetTime((frame + 1) / 25.0 + rig.cameras[camera].offset_s);
    const ImageF later = RenderPinhole(setup.scene, rig.cameras[camera].camera, shading).color;
    EXPECT_GT(MaxDifference(recorded, later), 0.05) << camera;
  }
}

TEST(SyntheticRigTest, InterlacedFramesTakeTheirFieldsHalfAFrameApart) {
  SceneSetup setup = MovingScene();
  for (const Interlacing interlacing : {Interlacing::kTopFirst, Interlacing::kBottomFirst}) {
    SyntheticRigOptions options = SmallRig();
    options.interlacing = interlacing;
    const SyntheticRig rig = MakeSyntheticRig(options);
    const ImageF recorded = RenderRigFrame(&setup.scene, rig, 2, 4, {}, 1);
    const double t = 4 / 25.0 + rig.cameras[2].offset_s;
    setup.scene.SetTime(t);
    const ImageF first = RenderPinhole(setup.scene, rig.cameras[2].camera, {}).color;
    setup.scene.SetTime(t + 1 / 50.0);
    const ImageF second = RenderPinhole(setup.scene, rig.cameras[2].camera, {}).color;
    const int first_row = interlacing == Interlacing::kTopFirst ? 0 : 1;
    EXPECT_EQ(MaxDifference(recorded, first, first_row, 2), 0);
    EXPECT_EQ(MaxDifference(recorded, second, 1 - first_row, 2), 0);
    EXPECT_GT(MaxDifference(recorded, first, 1 - first_row, 2), 0.05);
  }
}

TEST(SyntheticRigTest, BadOptionsAreNamed) {
  SyntheticRigOptions options = SmallRig();
  options.offsets_s = {0.1, 0, 0, 0, 0, 0};
  try {
    MakeSyntheticRig(options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "the offsets average 0.0166667 s; they must average 0");
  }
  options.offsets_s = {0.1, -0.1};
  EXPECT_THROW(MakeSyntheticRig(options), InputError);
  options = SmallRig();
  options.max_rotation_deg = 40;
  EXPECT_THROW(MakeSyntheticRig(options), InputError);
}

}  // namespace
}  // namespace rayset::scene
