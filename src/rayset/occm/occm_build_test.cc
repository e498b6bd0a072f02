#include "rayset/occm/occm_build.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "rayset/scene/scene_loader.h"
#include "rayset/scene/scene_objects.h"

namespace rayset::occm {
namespace {

scene::SceneSetup BallScene() {
  return scene::MakeMeshScene(scene::MakeDisplacedSphere(Vec3::Zero(), 1.0, 24, 48, 0.08), {},
                              "ball");
}

TEST(OccmBuildTest, RaySamplingAndDepthParallelImagesGiveTheSameMosaics) {
  const scene::SceneSetup setup = BallScene();
  const int object = scene::FindObject(setup.scene, "");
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
TEST(OccmBuildTest, SilhouetteCoveragesMatchAFinerParallelView) {
  const scene::SceneSetup setup = BallScene();
  const int object = scene::FindObject(setup.scene, "");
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

}  // namespace
}  // namespace rayset::occm
