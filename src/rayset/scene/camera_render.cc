#include "rayset/scene/camera_render.h"

#include <limits>
#include <memory>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"

namespace rayset::scene {
namespace {

RenderedView AllocateView(int width, int height) {
  RenderedView view;
  view.color = ImageF(width, height, 3, 0.f);
  view.depth_z = ImageF(width, height, 1, std::numeric_limits<float>::infinity());
  view.normal = ImageF(width, height, 3, 0.f);
  view.object_id = Image<std::int32_t>(width, height, 1, -1);
  return view;
}

// The shared per-pixel loop: `pixel_ray(x, y)` gives the ray and the factor that turns distance
// along it into depth along the optical axis.
template <typename PixelRay>
RenderedView RenderRows(const Scene& scene, int width, int height, const ShadingOptions& shading,
                        const char* progress_label, const PixelRay& pixel_ray) {
  shading.Check();
  RenderedView view = AllocateView(width, height);
  std::unique_ptr<Progress> progress;
  if (progress_label[0] != '\0') progress = std::make_unique<Progress>(progress_label, height);
  ParallelFor(0, height, [&](std::int64_t row) {
    const int y = int(row);
    float* color = view.color.row(y);
    float* depth = view.depth_z.row(y);
    float* normal = view.normal.row(y);
    std::int32_t* id = view.object_id.row(y);
    for (int x = 0; x < width; ++x) {
      const auto [ray, depth_per_distance] = pixel_ray(x + 0.5, y + 0.5);
      const RaySample sample = scene.Trace(ray, shading);
      for (int c = 0; c < 3; ++c) {
        color[3 * x + c] = float(sample.color[c]);
        normal[3 * x + c] = float(sample.normal[c]);
      }
      if (sample.object_id >= 0) depth[x] = float(sample.depth_m * depth_per_distance);
      id[x] = sample.object_id;
    }
    if (progress) progress->Advance();
  });
  return view;
}

}  // namespace

void ParallelCamera::Check() const {
  CheckInput(width > 0 && height > 0, "parallel camera size {}x{} must be positive", width, height);
  CheckInput(std::isfinite(pixel_size_m) && pixel_size_m > 0,
             "parallel camera pixel size {} must be positive", pixel_size_m);
  CheckInput(std::isfinite(cx) && std::isfinite(cy), "principal point must be finite");
  RigidFromMatrix(world_from_cam.matrix(), "parallel camera");
}

Ray ParallelCamera::PixelRay(double x, double y) const {
  const Vec3 origin_cam((x - cx) * pixel_size_m, (y - cy) * pixel_size_m, 0);
  return Ray(world_from_cam * origin_cam, world_from_cam.linear().col(2));
}

RenderedView RenderPinhole(const Scene& scene, const PinholeCamera& camera,
                           const ShadingOptions& shading, const char* progress_label) {
  const Mat3 world_from_cam = camera.world_from_cam().linear();
  const Vec3 center = camera.center();
  return RenderRows(scene, camera.width(), camera.height(), shading, progress_label,
                    [&](double x, double y) {
                      // The camera-frame direction has z = 1, so z-depth = distance / |d|.
                      const Vec3 direction_cam = camera.PixelDirectionCam(x, y);
                      return std::make_pair(Ray(center, world_from_cam * direction_cam),
                                            1.0 / direction_cam.norm());
                    });
}

RenderedView RenderParallel(const Scene& scene, const ParallelCamera& camera,
                            const ShadingOptions& shading, const char* progress_label) {
  camera.Check();
  return RenderRows(scene, camera.width, camera.height, shading, progress_label,
                    [&](double x, double y) { return std::make_pair(camera.PixelRay(x, y), 1.0); });
}

}  // namespace rayset::scene
