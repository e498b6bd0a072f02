#include "apps/rayset/occm_pipeline.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/test_data.h"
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
  options.coverage_rays = 1;  // the images are point samples too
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

// The silhouette samples' coverages against a parallel view of the same rays at 8 × 8 pixels a
// cell (the scene module's parallel camera): about one 16th of a cell off on average, where a
// point sample (coverage 0 or 1) is off by a quarter.
TEST(OccmPipelineTest, SilhouetteCoveragesMatchAFinerParallelView) {
  const scene::SceneSetup setup = BallScene();
  const int object = FindOccmObject(setup.scene, "");
  OccmBuildOptions options;
  options.sampling.mosaics = 40;
  const raysets::OccmRayset rayset = OccmRaysetForObject(setup.scene, object, options);
  const raysets::Occm occm = BuildOccmFromScene(setup.scene, rayset, options);
  options.coverage_rays = 1;
  const raysets::Occm points = BuildOccmFromScene(setup.scene, rayset, options);
  const raysets::OccmSize& size = rayset.size();
  constexpr int kFine = 8;
  double error = 0, point_error = 0;
  int cells = 0;
  for (int j : {0, 5, 17}) {
    const scene::RenderedView view = scene::RenderParallel(
        setup.scene, DepthParallelCamera(rayset, j, 1.01 * rayset.cylinder().radius_m, kFine),
        options.shading);
    for (int c = 0; c < size.mosaics; ++c) {
      const int i = size.mosaics - 1 - c;  // image x runs against r
      for (int k = 0; k < size.rows; ++k) {
        int hits = 0;
        for (int y = 0; y < kFine; ++y)
          for (int x = 0; x < kFine; ++x)
            hits += view.object_id.at(c * kFine + x, k * kFine + y) == object;
        const double truth = double(hits) / (kFine * kFine);
        if (truth == 0 || truth == 1) continue;
        ++cells;
        error += std::abs(occm.coverage(i, j, k) / 255.0 - truth);
        point_error += std::abs(points.coverage(i, j, k) / 255.0 - truth);
      }
    }
  }
  ASSERT_GT(cells, 3 * 100);
  EXPECT_LT(error / cells, 0.07);
  EXPECT_GT(point_error / cells, 0.2);
  std::printf("silhouette cells %d: coverage off by %.3f on average, point samples by %.3f\n",
              cells, error / cells, point_error / cells);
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
  testing::ExpectVideoOfFrames(result.video_path, result.frame_paths);
  EXPECT_THROW(WriteOccmTurnaround(setup.scene, "floor", dir, build, orbit), InputError);
}

// A 200 x 200 view `distance_radii` from the cylinder's axis at azimuth `azimuth_rad`, at
// `height_fraction` of the half height, looking at the axis below its own height (so the
// post-warp turns the view), the cylinder's height filling 0.9 of the image at the axis.
PinholeCamera MeshView(const raysets::OccmCylinder& cylinder, double distance_radii,
                       double height_fraction, double azimuth_rad) {
  const double distance = distance_radii * cylinder.radius_m;
  const double z = height_fraction * cylinder.height_m / 2;
  Intrinsics k;
  k.width = k.height = 200;
  k.fx = k.fy = 0.9 * 200 * distance / (cylinder.height_m + 2 * std::abs(z));
  k.cx = k.cy = 100;
  const Isometry3& frame = cylinder.world_from_cylinder;
  const Vec3 center =
      frame * Vec3(distance * std::cos(azimuth_rad), distance * std::sin(azimuth_rad), z);
  return PinholeCamera(k, LookAt(center, frame * Vec3(0, 0, 0.3 * z), frame.linear().col(2)));
}

struct MeshTarget {
  double psnr_db, iou;
};

// The targets against direct ray tracing (CompareOccmViewWithRayTracing: 3 x 3 rays a
// pixel) for a far telephoto, a middle and a close wide-angle view of an OCCM built with the
// defaults of `rayset occm build` (336 samples along the larger side, the thesis's Buddha rows,
// which it rendered into 320-pixel views); the object spans about 180 of the 200 pixels.
void ExpectMeshMatchesRayTracing(const std::string& path, char up, const MeshTarget& target) {
  RAYSET_SKIP_WITHOUT_DATA(std::filesystem::exists(path), path);
  const scene::SceneSetup setup = scene::LoadScene(path, up);
  const int object = FindOccmObject(setup.scene, "");
  const OccmBuildOptions options;
  const raysets::OccmRayset rayset = OccmRaysetForObject(setup.scene, object, options);
  const raysets::Occm occm = BuildOccmFromScene(setup.scene, rayset, options);
  render::OccmRenderer renderer(occm);
  struct View {
    double distance_radii, height_fraction, azimuth_rad;
  };
  for (const View& v : {View{6, 0.1, 0.3}, View{2.2, -0.4, 1.9}, View{1.6, 0, 5.0}}) {
    const PinholeCamera camera =
        MeshView(rayset.cylinder(), v.distance_radii, v.height_fraction, v.azimuth_rad);
    const OccmViewComparison result = CompareOccmViewWithRayTracing(
        setup.scene, object, camera, renderer.Render(camera), options.shading, 3);
    EXPECT_GE(result.psnr_db, target.psnr_db) << path << " at " << v.distance_radii << " radii";
    EXPECT_GE(result.iou, target.iou) << path << " at " << v.distance_radii << " radii";
    std::printf("%s, %.1f radii, height %+.1f: PSNR %.2f dB (silhouette %.2f dB), IoU %.4f\n",
                path.c_str(), v.distance_radii, v.height_fraction, result.psnr_db,
                result.silhouette_psnr_db, result.iou);
  }
}

TEST(OccmPipelineTest, BunnyViewsMatchRayTracing) {
  ExpectMeshMatchesRayTracing("/usr/share/doc/opencv-doc/examples/viz/data/bunny.ply", 'y',
                              {30, 0.98});
}

// A mesh the renderer was not tuned on (docs/occm.md: at resolution 200, about one sample a
// pixel, its close wide-angle view is 29.9 dB; the other targets hold there too).
TEST(OccmPipelineTest, ParasaurolophusViewsMatchRayTracing) {
  ExpectMeshMatchesRayTracing(
      "/usr/share/doc/opencv-doc/examples/surface_matching/data/parasaurolophus_6700.ply", 'x',
      {30, 0.98});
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
