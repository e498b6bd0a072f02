// Light slab rendering against direct ray tracing (3.3.1): cameras between the slab's camera
// samples, the built-in scene, PSNR over the pixels the slab covers. docs/lightfield.md quotes
// the table this test prints.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/image_metrics.h"
#include "rayset/core/io/image_io.h"
#include "rayset/render/light_slab_layout.h"
#include "rayset/render/light_slab_renderer.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/default_scene.h"
#include "rayset/scene/rayset_sampler.h"

namespace rayset::render {
namespace {

TEST(LightSlabEvaluationTest, QuadrilinearBeatsNearestAndDepthCorrectionBeatsPlain) {
  scene::DefaultSceneOptions scene_options;
  scene_options.include_bunny = false;
  const scene::SceneSetup setup = scene::MakeDefaultScene(scene_options);
  const scene::ShadingOptions shading;

  LightSlabLayout layout;
  layout.focal_center = setup.view_target;
  layout.distance_m = setup.view_distance_m;
  layout.uv_size_m = 1.2;
  layout.st_size_m = 3;
  layout.uv_samples = 6;
  layout.st_samples = 128;
  const raysets::LightSlab slab = MakeLightSlab(layout);
  const LightSlabRenderer renderer(slab, scene::SampleRayset(setup.scene, slab, shading));

  // Cameras between the camera samples, at the slab's angular resolution.
  const PinholeCamera centre = SlabCentreCamera(slab, 96, 96);
  const double step = slab.lattice().axis(0).step;
  const std::vector<std::pair<double, double>> offsets = {{0.5, 0.5}, {0.3, -0.6}, {-0.45, 0.2}};

  const SlabInterpolation modes[] = {SlabInterpolation::kNearest, SlabInterpolation::kBilinearSt,
                                     SlabInterpolation::kQuadrilinear,
                                     SlabInterpolation::kDepthCorrected};
  double psnr[4] = {0, 0, 0, 0};
  for (const auto& [du, dv] : offsets) {
    Isometry3 pose = centre.world_from_cam();
    pose.translation() += du * step * slab.uv_plane().a_axis + dv * step * slab.uv_plane().b_axis;
    const PinholeCamera camera(centre.intrinsics(), pose);
    const ImageU8 truth = LinearToSrgb8(scene::RenderPinhole(setup.scene, camera, shading).color);
    // Compare where every mode has data: the pixel's ray lies within the sampled region.
    ImageU8 mask(camera.width(), camera.height(), 1, 0);
    for (int y = 0; y < camera.height(); ++y)
      for (int x = 0; x < camera.width(); ++x) {
        const std::optional<Params> p = slab.Reverse(camera.PixelRay(x + 0.5, y + 0.5));
        bool inside = bool(p);
        for (int d = 0; inside && d < 4; ++d) {
          const double c = slab.lattice().axis(d).Index((*p)[d]);
          inside = c >= 0 && c <= slab.lattice().axis(d).count - 1;
        }
        mask.at(x, y) = inside ? 255 : 0;
      }
    for (int m = 0; m < 4; ++m) {
      LightSlabRenderOptions options;
      options.interpolation = modes[m];
      const ImageU8 image = LinearToSrgb8(renderer.Render(camera, options).color);
      psnr[m] += ImagePsnrDb(image, truth, &mask) / double(offsets.size());
    }
  }
  std::printf("light slab %dx%dx%dx%d vs ray tracing, mean PSNR over %zu cameras:\n",
              layout.uv_samples, layout.uv_samples, layout.st_samples, layout.st_samples,
              offsets.size());
  for (int m = 0; m < 4; ++m) std::printf("  %-13s %6.2f dB\n", ToString(modes[m]), psnr[m]);
  RecordProperty("psnr_nearest_db", std::to_string(psnr[0]));
  RecordProperty("psnr_quadrilinear_db", std::to_string(psnr[2]));
  RecordProperty("psnr_depth_db", std::to_string(psnr[3]));

  EXPECT_GT(psnr[2], psnr[0] + 0.5);
  EXPECT_GT(psnr[3], psnr[2] + 0.75);
}

}  // namespace
}  // namespace rayset::render
