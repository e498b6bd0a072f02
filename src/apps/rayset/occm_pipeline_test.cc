#include "apps/rayset/occm_pipeline.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "rayset/core/io/image_io.h"
#include "rayset/scene/scene_loader.h"

namespace rayset::cli {
namespace {

scene::SceneSetup BallScene() {
  return scene::MakeMeshScene(scene::MakeDisplacedSphere(Vec3::Zero(), 1.0, 24, 48, 0.08), {},
                              "ball");
}

TEST(OccmPipelineTest, RaySamplingAndDepthParallelImagesGiveTheSameMosaics) {
  const scene::SceneSetup setup = BallScene();
  const int object = FindOccmObject(setup.scene, "");
  OccmBuildOptions options;
  options.sampling.mosaics = 40;
  options.depth_bits = 16;
  const raysets::OccmRayset rayset = OccmRaysetForObject(setup.scene, object, options);
  EXPECT_NEAR(rayset.radius_step_m(), rayset.row_step_m(), 1e-12);
  const raysets::Occm direct = BuildOccmFromScene(setup.scene, rayset, options);
  const raysets::Occm converted = BuildOccmFromDepthParallelImages(setup.scene, rayset, options);
  const raysets::OccmSize& size = rayset.size();
  std::int64_t hits = 0, different = 0;
  for (int j = 0; j < size.angles; ++j) {
    for (int i = 0; i < size.mosaics; ++i) {
      for (int k = 0; k < size.rows; ++k) {
        const int a = direct.depth_code(i, j, k), b = converted.depth_code(i, j, k);
        ASSERT_EQ(a == 0, b == 0) << "mosaic " << i << " angle " << j << " row " << k;
        ASSERT_LE(std::abs(a - b), 2) << "mosaic " << i << " angle " << j << " row " << k;
        hits += a != 0;
        for (int ch = 0; ch < 3; ++ch) {
          const int ca = direct.color_column(i, j)[3 * k + ch];
          const int cb = converted.color_column(i, j)[3 * k + ch];
          ASSERT_LE(std::abs(ca - cb), 1);
          different += ca != cb;
        }
      }
    }
  }
  // The ball fills most of the cylinder's rays, and the colours agree but for rare roundings.
  EXPECT_GT(hits, size.samples() / 2);
  EXPECT_LT(different, size.samples() / 200);
}

TEST(OccmPipelineTest, TurnaroundWritesTheOccmFramesAndVideo) {
  const scene::SceneSetup setup = BallScene();
  const std::string dir =
      (std::filesystem::temp_directory_path() / "rayset_occm_turnaround").string();
  std::filesystem::remove_all(dir);
  OccmBuildOptions build;
  build.sampling.mosaics = 24;
  OrbitOptions orbit;
  orbit.frames = 3;
  orbit.width_px = 64;
  orbit.height_px = 48;
  const OccmTurnaround result = WriteOccmTurnaround(setup.scene, "ball", dir, build, orbit);
  EXPECT_EQ(result.size.mosaics, 24);
  EXPECT_EQ(raysets::ReadOccm(result.occm_path).size().angles, result.size.angles);
  ASSERT_EQ(result.frame_paths.size(), 3u);
  EXPECT_EQ(ReadImageRgb(result.frame_paths[2]).width(), 64);
  EXPECT_GT(std::filesystem::file_size(result.video_path), 0u);
  EXPECT_THROW(WriteOccmTurnaround(setup.scene, "floor", dir, build, orbit), InputError);
}

TEST(OccmPipelineTest, OrbitStaysOutsideTheCylinderWithinItsHeight) {
  raysets::OccmCylinder cylinder;
  cylinder.radius_m = 0.5;
  cylinder.height_m = 2;
  OrbitOptions options;
  options.frames = 12;
  for (const PinholeCamera& camera : OrbitCameras(cylinder, options)) {
    EXPECT_EQ(render::OccmViewpointProblem(cylinder, camera.center()), "");
    EXPECT_NEAR(std::hypot(camera.center().x(), camera.center().y()), 1.5, 1e-12);
  }
  options.distance_radii = 0.5;
  EXPECT_THROW(OrbitCameras(cylinder, options), InputError);
}

}  // namespace
}  // namespace rayset::cli
