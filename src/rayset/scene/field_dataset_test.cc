#include "rayset/scene/field_dataset.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/io/transforms.h"

namespace rayset::scene {
namespace {

namespace fs = std::filesystem;

// A glossy sphere before a diffuse wall, seen by a 2 x 2 planar rig (one held-out camera).
struct Fixture {
  Scene scene;
  CameraRig rig;
  Fixture() {
    Material glossy;
    glossy.diffuse = Texture::Constant(Vec3::Constant(0.5));
    glossy.specular = Vec3::Constant(0.3);
    glossy.shininess = 30;
    Material matte;
    matte.diffuse = Texture::Constant(Vec3::Constant(0.6));
    scene.AddSphere({Vec3(0, 0, 0), 0.4}, glossy, "ball");
    Rectangle wall;
    wall.corner = Vec3(-3, 1, -3);
    wall.edge_u = Vec3(6, 0, 0);
    wall.edge_v = Vec3(0, 0, 6);
    scene.AddRectangle(wall, matte, "wall");
    scene.AddLight(Light::Point(Vec3(1, -3, 2), Vec3::Constant(20)));
    scene.Commit();
    CameraRigOptions options;
    options.cols = options.rows = 2;
    options.width = 24;
    options.height = 18;
    options.focal_px = 20;
    options.distance_m = 3;
    rig = MakeCameraRig(options);
  }
};

TEST(FieldDataset, WritesViewsDepthDisparityMasksAndCameras) {
  const Fixture f;
  const std::string dir = ::testing::TempDir() + "/field_dataset";
  fs::remove_all(dir);
  fs::create_directories(dir + "/heldout");
  ViewRenderOptions options;
  options.supersampling = 1;
  WriteFieldDataset(f.scene, f.rig, options, dir);

  const std::vector<std::string> files = FieldDatasetFiles(f.rig, dir);
  ASSERT_EQ(files.size(), 4u * 3 + 1 + 1u * 3 + 1);
  for (const std::string& file : files) EXPECT_TRUE(fs::is_regular_file(file)) << file;

  // transforms.json gives back the rig's cameras, grid cells and surface.
  const CameraSet field = ReadTransforms(dir + "/transforms.json");
  ASSERT_EQ(field.frames.size(), 4u);
  ASSERT_TRUE(field.field.has_value());
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR((field.frames[i].camera.center() - f.rig.cameras[i].center()).norm(), 0, 1e-9);
    EXPECT_EQ(field.frames[i].grid, f.rig.grid[i]);
    // d = f_px · baseline / z from the depth map written beside it.
    const ImageF depth = ReadPfm(dir + fmt::format("/{:04d}_depth.pfm", i));
    const ImageF disparity = ReadPfm(field.frames[i].disparity_path);
    for (int y = 0; y < 18; ++y)
      for (int x = 0; x < 24; ++x)
        EXPECT_NEAR(disparity.at(x, y), 20 * f.rig.baseline_m / depth.at(x, y), 1e-5);
  }

  // The held-out view's mask: 0 on the glossy ball (the image centre), 255 on the wall (a
  // corner).
  const CameraSet heldout = ReadTransforms(dir + "/heldout/transforms.json");
  ASSERT_EQ(heldout.frames.size(), 1u);
  const ImageU8 mask = ReadImageGray(heldout.frames[0].mask_path);
  EXPECT_EQ(mask.at(12, 9), 0);
  EXPECT_EQ(mask.at(0, 0), 255);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rayset::scene
