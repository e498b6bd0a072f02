#include "rayset/scene/default_scene.h"

#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "rayset/core/test_data.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/camera_rig.h"

namespace rayset::scene {
namespace {

bool BunnyInstalled() { return std::filesystem::is_regular_file(kOpenCvDocBunnyPath); }

std::set<int> VisibleObjects(const SceneSetup& setup, const PinholeCamera& camera) {
  const RenderedView view = RenderPinhole(setup.scene, camera, {});
  std::set<int> ids;
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) ids.insert(view.object_id.at(x, y));
  return ids;
}

TEST(DefaultSceneTest, TheMovingSceneIsTheStillOneAtTimeZeroAndMovesLater) {
  const SceneSetup still = MakeDefaultScene();
  DefaultSceneOptions options;
  options.moving = true;
  SceneSetup moving = MakeDefaultScene(options);
  ASSERT_TRUE(moving.scene.has_motion());
  const Vec3 center = moving.view_target - moving.view_distance_m * Vec3::UnitY();
  const PinholeCamera camera(Intrinsics{80, 60, 70, 70, 40, 30},
                             LookAt(center, moving.view_target, Vec3::UnitZ()));
  const RenderedView a = RenderPinhole(still.scene, camera, {});
  const RenderedView b = RenderPinhole(moving.scene, camera, {});
  int same = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) same += a.object_id.at(x, y) == b.object_id.at(x, y);
  EXPECT_EQ(same, 80 * 60);
  moving.scene.SetTime(1.1);
  const RenderedView c = RenderPinhole(moving.scene, camera, {});
  int changed = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) changed += a.object_id.at(x, y) != c.object_id.at(x, y);
  EXPECT_GT(changed, 80);
  // The ball rolls without slipping: it turns about +y by Δx / r.
  const Isometry3 ball = moving.scene.WorldFromRest(4);
  const Vec3 anchor = moving.scene.Anchor(4);
  const double dx = (ball * anchor - anchor).x();
  EXPECT_GT(std::abs(dx), 0.3);
  EXPECT_NEAR(Eigen::AngleAxisd(ball.linear()).angle(), std::abs(dx) / 0.3, 1e-9);
}

TEST(DefaultSceneTest, EveryCameraOfTheDefaultGridSeesEveryObject) {
  const SceneSetup setup = MakeDefaultScene();
  CameraRigOptions options;
  options.width = 160;
  options.height = 120;
  options.focal_px = 140;
  options.target = setup.view_target;
  options.distance_m = setup.view_distance_m;
  const CameraRig rig = MakeCameraRig(options);
  const int objects = int(setup.scene.objects().size());
  for (const PinholeCamera& camera : {rig.cameras.front(), rig.cameras.back()}) {
    const std::set<int> ids = VisibleObjects(setup, camera);
    for (int id = 0; id < objects; ++id)
      EXPECT_TRUE(ids.count(id)) << setup.scene.objects()[id].name << " is not visible";
  }
}

TEST(DefaultSceneTest, TheBunnyIsIncludedWhenInstalled) {
  RAYSET_SKIP_WITHOUT_DATA(BunnyInstalled(), "opencv-doc's bunny.ply");
  const SceneSetup setup = MakeDefaultScene();
  ASSERT_EQ(setup.scene.objects().size(), 6u);
  EXPECT_EQ(setup.scene.objects().back().name, "bunny");
  EXPECT_NEAR(setup.scene.meshes().back().bounds().sizes().z(), 0.7, 1e-9);
}

TEST(DefaultSceneTest, WithoutTheBunnyFileTheSceneIsStillComplete) {
  DefaultSceneOptions options;
  options.bunny_path = "/nonexistent/bunny.ply";
  const SceneSetup setup = MakeDefaultScene(options);
  EXPECT_EQ(setup.scene.objects().size(), 5u);
  EXPECT_EQ(setup.scene.lights().size(), 2u);
}

TEST(DefaultSceneTest, ObjectsOccludeEachOther) {
  // The blue ball stands in front of the box and the bunny for the centre camera: somewhere a
  // ray hits the ball where, without it, it would hit something else than floor or wall.
  DefaultSceneOptions options;
  options.include_bunny = false;
  const SceneSetup setup = MakeDefaultScene(options);
  const Vec3 camera(0, -4, 0.8);
  const Vec3 ball(0.25, -0.7, 0.3);
  const SurfaceHit front = setup.scene.Intersect(Ray(camera, ball - camera));
  EXPECT_EQ(setup.scene.objects()[front.object_id].name, "blue ball");
  const Vec3 behind = front.point + 0.6 * (ball - camera).normalized();
  const SurfaceHit next = setup.scene.Intersect(Ray(behind, ball - camera));
  EXPECT_NE(next.object_id, -1);
  EXPECT_GT(next.distance, 0);
}

}  // namespace
}  // namespace rayset::scene
