#include "rayset/scene/camera_render.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::scene {
namespace {

Material Grey() {
  Material material;
  material.diffuse = Texture::Checker(Vec3::Constant(0.2), Vec3::Constant(0.8), 0.3);
  return material;
}

// A wall y = 5 facing cameras at the origin that look along +y, and a sphere in front of it.
Scene WallAndSphere() {
  Scene scene;
  Rectangle wall;
  wall.corner = Vec3(-20, 5, -20);
  wall.edge_u = Vec3(40, 0, 0);
  wall.edge_v = Vec3(0, 0, 40);
  scene.AddRectangle(wall, Grey(), "wall");
  scene.AddSphere({Vec3(0.4, 3, 0.1), 0.5}, Grey(), "sphere");
  scene.AddLight(Light::Directional(Vec3(0.2, 1, -0.5), Vec3::Ones()));
  scene.SetAmbient(Vec3::Constant(0.1));
  scene.Commit();
  return scene;
}

PinholeCamera ForwardCamera(double k1 = 0) {
  Intrinsics intrinsics;
  intrinsics.width = 64;
  intrinsics.height = 48;
  intrinsics.fx = intrinsics.fy = 50;
  intrinsics.cx = 32;
  intrinsics.cy = 24;
  intrinsics.k1 = k1;
  return PinholeCamera(intrinsics, LookAt(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ()));
}

TEST(CameraRenderTest, PinholeDepthIsAlongTheOpticalAxis) {
  const Scene scene = WallAndSphere();
  const PinholeCamera camera = ForwardCamera();
  const RenderedView view = RenderPinhole(scene, camera, {});
  int wall_pixels = 0, sphere_pixels = 0;
  for (int y = 0; y < camera.height(); ++y) {
    for (int x = 0; x < camera.width(); ++x) {
      const int id = view.object_id.at(x, y);
      if (id == 0) {
        ++wall_pixels;
        EXPECT_NEAR(view.depth_z.at(x, y), 5.0, 5e-6) << x << "," << y;
        EXPECT_NEAR(view.normal.at(x, y, 1), -1.0, 1e-6);
      } else {
        ASSERT_EQ(id, 1);
        ++sphere_pixels;
        // The hit point projects back onto its pixel at its depth.
        const Ray ray = camera.PixelRay(x + 0.5, y + 0.5);
        const double cos_axis = ray.direction.dot(camera.forward());
        const Vec3 point = ray.At(view.depth_z.at(x, y) / cos_axis);
        EXPECT_NEAR((point - Vec3(0.4, 3, 0.1)).norm(), 0.5, 1e-5);
      }
    }
  }
  EXPECT_GT(wall_pixels, 0);
  EXPECT_GT(sphere_pixels, 0);
}

// A supersampled pixel's colour is the mean of its sub-pixel rays; its geometry is the centre
// ray's, as without supersampling.
TEST(CameraRenderTest, SupersamplingAveragesSubPixelRaysAndKeepsCentreGeometry) {
  const Scene scene = WallAndSphere();
  const PinholeCamera camera = ForwardCamera();
  const RenderedView single = RenderPinhole(scene, camera, {});
  for (const int n : {2, 3}) {
    const RenderedView view = RenderPinhole(scene, camera, {}, "", n);
    for (int y = 0; y < camera.height(); ++y)
      for (int x = 0; x < camera.width(); ++x) {
        ASSERT_EQ(view.object_id.at(x, y), single.object_id.at(x, y));
        ASSERT_EQ(view.depth_z.at(x, y), single.depth_z.at(x, y));
        ASSERT_EQ(view.normal.at(x, y, 1), single.normal.at(x, y, 1));
      }
    int mixed = 0;
    for (int y = 0; y < camera.height(); ++y)
      for (int x = 0; x < camera.width(); ++x) {
        Vec3 mean = Vec3::Zero();
        for (int sy = 0; sy < n; ++sy)
          for (int sx = 0; sx < n; ++sx)
            mean += scene.Trace(camera.PixelRay(x + (sx + 0.5) / n, y + (sy + 0.5) / n), {}).color;
        mean /= n * n;
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(view.color.at(x, y, c), mean[c], 1e-6);
        // Pixels on the sphere's outline and on checker edges mix two colours.
        mixed += std::abs(view.color.at(x, y, 0) - single.color.at(x, y, 0)) > 0.01f;
      }
    EXPECT_GT(mixed, 20) << n;
  }
  EXPECT_THROW(RenderPinhole(scene, camera, {}, "", 0), InputError);
}

TEST(CameraRenderTest, DistortedCameraTracesItsUndistortedRays) {
  const Scene scene = WallAndSphere();
  const PinholeCamera camera = ForwardCamera(-0.2);
  const RenderedView view = RenderPinhole(scene, camera, {});
  for (const auto& [x, y] : {std::pair{2, 3}, std::pair{40, 30}, std::pair{63, 47}}) {
    const RaySample sample = scene.Trace(camera.PixelRay(x + 0.5, y + 0.5), {});
    EXPECT_EQ(view.object_id.at(x, y), sample.object_id);
    EXPECT_FLOAT_EQ(view.color.at(x, y, 0), float(sample.color.x()));
  }
}

TEST(CameraRenderTest, ParallelCameraDepthIsTheDistanceAlongTheRay) {
  const Scene scene = WallAndSphere();
  ParallelCamera camera;
  camera.width = 40;
  camera.height = 40;
  camera.pixel_size_m = 0.05;
  camera.cx = camera.cy = 20;
  camera.world_from_cam = LookAt(Vec3(0.4, 0, 0.1), Vec3(0.4, 1, 0.1), Vec3::UnitZ());
  const RenderedView view = RenderParallel(scene, camera, {});
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const double dx = (x + 0.5 - 20) * 0.05, dz = (y + 0.5 - 20) * 0.05;
      const double r2 = dx * dx + dz * dz;
      if (r2 < 0.25) {
        ASSERT_EQ(view.object_id.at(x, y), 1);
        EXPECT_NEAR(view.depth_z.at(x, y), 3 - std::sqrt(0.25 - r2), 1e-5);
      } else {
        ASSERT_EQ(view.object_id.at(x, y), 0);
        EXPECT_NEAR(view.depth_z.at(x, y), 5.0, 1e-5);
      }
    }
  }
}

TEST(CameraRenderTest, ResultsDoNotDependOnTheThreadCount) {
  const Scene scene = WallAndSphere();
  const PinholeCamera camera = ForwardCamera();
  SetNumThreads(1);
  const RenderedView one = RenderPinhole(scene, camera, {});
  SetNumThreads(2);
  const RenderedView two = RenderPinhole(scene, camera, {});
  SetNumThreads(0);
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(one.color.at(x, y, c), two.color.at(x, y, c));
}

}  // namespace
}  // namespace rayset::scene
