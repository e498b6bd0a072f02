#include "rayset/scene/scene_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

// An axis-aligned cube of side 0.2 m centred on (5, −3, 2), as OBJ: far from the origin and
// much smaller than the 1 m that a staged mesh is scaled to.
std::string WriteCubeObj() {
  const auto dir = std::filesystem::temp_directory_path() / "rayset_scene_loader_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "cube.obj").string();
  std::ofstream obj(path);
  for (int i = 0; i < 8; ++i)
    obj << "v " << 5 + ((i & 1) ? 0.1 : -0.1) << " " << -3 + ((i & 2) ? 0.1 : -0.1) << " "
        << 2 + ((i & 4) ? 0.1 : -0.1) << "\n";
  // Faces by their corner indices (1-based), each a quad.
  obj << "f 1 2 4 3\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n";
  return path;
}

TEST(SceneLoaderTest, AsIsKeepsTheMeshInItsOwnCoordinates) {
  const SceneSetup setup = LoadScene(WriteCubeObj(), 'y', MeshStaging::kAsIs);
  ASSERT_EQ(setup.scene.objects().size(), 1u);  // no floor, no wall
  EXPECT_TRUE(setup.scene.bounds().min().isApprox(Vec3(4.9, -3.1, 1.9), 1e-6));
  EXPECT_TRUE(setup.scene.bounds().max().isApprox(Vec3(5.1, -2.9, 2.1), 1e-6));
  // A ray at the cube's face from 2 m in front meets it 1.9 m on; one past it meets nothing.
  const SurfaceHit face = setup.scene.Intersect(Ray(Vec3(5, -5, 2), Vec3::UnitY()));
  EXPECT_NEAR(face.distance, 1.9, 1e-6);  // assimp reads floats
  EXPECT_TRUE(face.geometric_normal.isApprox(-Vec3::UnitY(), 1e-6));
  EXPECT_EQ(setup.scene.Intersect(Ray(Vec3(5, -5, 2.5), Vec3::UnitY())).object_id, -1);
  EXPECT_EQ(setup.scene.Intersect(Ray(Vec3(5, -3, 1.5), -Vec3::UnitZ())).object_id, -1);
  EXPECT_EQ(setup.scene.lights().size(), 2u);
  EXPECT_TRUE(setup.view_target.isApprox(Vec3(5, -3, 2), 1e-6));
}

TEST(SceneLoaderTest, ByDefaultAMeshStandsOnAFloorOneMetreTall) {
  const SceneSetup setup = LoadScene(WriteCubeObj(), 'z');
  ASSERT_EQ(setup.scene.objects().size(), 3u);  // floor, wall, mesh
  const Bounds3 cube = setup.scene.meshes().at(0).bounds();
  EXPECT_NEAR(cube.sizes().z(), 1.0, 1e-9);
  EXPECT_NEAR(cube.min().z(), 0.0, 1e-9);
  EXPECT_EQ(setup.scene.Intersect(Ray(Vec3(0, 0, 2), -Vec3::UnitZ())).object_id, 2);
}

TEST(SceneLoaderTest, AsIsAppliesToMeshFilesOnly) {
  try {
    LoadScene("default", 'y', MeshStaging::kAsIs);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "showing a scene as is applies to mesh files, not to 'default'");
  }
}

}  // namespace
}  // namespace rayset::scene
