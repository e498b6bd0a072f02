#include "rayset/occm/occm_evaluation.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "rayset/core/test_data.h"
#include "rayset/occm/occm_build.h"
#include "rayset/render/occm_renderer.h"
#include "rayset/scene/default_scene.h"
#include "rayset/scene/scene_loader.h"
#include "rayset/scene/scene_objects.h"

namespace rayset::occm {
namespace {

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
  const int object = scene::FindObject(setup.scene, "");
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

TEST(OccmEvaluationTest, BunnyViewsMatchRayTracing) {
  ExpectMeshMatchesRayTracing(scene::kOpenCvDocBunnyPath, 'y', {30, 0.98});
}

// A mesh the renderer was not tuned on (docs/occm.md: at resolution 200, about one sample a
// pixel, its close wide-angle view is 29.9 dB; the other targets hold there too).
TEST(OccmEvaluationTest, ParasaurolophusViewsMatchRayTracing) {
  ExpectMeshMatchesRayTracing(
      "/usr/share/doc/opencv-doc/examples/surface_matching/data/parasaurolophus_6700.ply", 'x',
      {30, 0.98});
}

}  // namespace
}  // namespace rayset::occm
