#include "rayset/scene/camera_render.h"

#include <limits>
#include <memory>

#include "rayset/core/error.h"
#include "rayset/core/limits.h"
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
// along it into depth along the optical axis. Colour is the mean of `supersampling`² rays on a
// regular grid over the pixel; the geometry is the centre ray's. Only the rows `rows` selects
// are traced; the others keep the values of a miss.
template <typename PixelRay>
RenderedView RenderRows(const Scene& scene, int width, int height, const ShadingOptions& shading,
                        const char* progress_label, int supersampling, const RowSet& rows,
                        const PixelRay& pixel_ray) {
  shading.Check();
  CheckInput(supersampling >= 1 && supersampling <= kMaxSupersampling,
             "supersampling {} must lie in [1, {}]", supersampling, kMaxSupersampling);
  CheckInput(rows.first >= 0 && rows.step >= 1, "rows from {} every {} must be >= 0 and >= 1",
             rows.first, rows.step);
  const int n = supersampling;
  // For odd n the middle sub-pixel's ray is the centre ray; for even n it is traced apart.
  const int centre = n % 2 == 1 ? (n / 2) * n + n / 2 : -1;
  const double inv_count = 1.0 / (n * n);
  RenderedView view = AllocateView(width, height);
  std::unique_ptr<Progress> progress;
  const int row_count = height > rows.first ? (height - rows.first + rows.step - 1) / rows.step : 0;
  if (progress_label[0] != '\0') progress = std::make_unique<Progress>(progress_label, row_count);
  ParallelFor(0, row_count, [&](std::int64_t row) {
    const int y = rows.first + int(row) * rows.step;
    float* color = view.color.row(y);
    float* depth = view.depth_z.row(y);
    float* normal = view.normal.row(y);
    std::int32_t* id = view.object_id.row(y);
    for (int x = 0; x < width; ++x) {
      auto trace = [&](double px, double py) {
        const auto [ray, depth_per_distance] = pixel_ray(px, py);
        RaySample sample = scene.Trace(ray, shading);
        sample.depth_m *= depth_per_distance;
        return sample;
      };
      Vec3 sum = Vec3::Zero();
      RaySample middle;
      for (int s = 0; s < n * n; ++s) {
        const RaySample sample = trace(x + (s % n + 0.5) / n, y + (s / n + 0.5) / n);
        sum += sample.color;
        if (s == centre) middle = sample;
      }
      if (centre < 0) middle = trace(x + 0.5, y + 0.5);
      for (int c = 0; c < 3; ++c) {
        color[3 * x + c] = float(sum[c] * inv_count);
        normal[3 * x + c] = float(middle.normal[c]);
      }
      if (middle.object_id >= 0) depth[x] = float(middle.depth_m);
      id[x] = middle.object_id;
    }
    if (progress) progress->Advance();
  });
  return view;
}

}  // namespace

void ParallelCamera::Check() const {
  CheckImageSize(width, height, "parallel camera");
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
                           const ShadingOptions& shading, const char* progress_label,
                           int supersampling, const RowSet& rows) {
  const Mat3 world_from_cam = camera.world_from_cam().linear();
  const Vec3 center = camera.center();
  return RenderRows(scene, camera.width(), camera.height(), shading, progress_label, supersampling,
                    rows, [&](double x, double y) {
                      // The camera-frame direction has z = 1, so z-depth = distance / |d|.
                      const Vec3 direction_cam = camera.PixelDirectionCam(x, y);
                      return std::make_pair(Ray(center, world_from_cam * direction_cam),
                                            1.0 / direction_cam.norm());
                    });
}

RenderedView RenderParallel(const Scene& scene, const ParallelCamera& camera,
                            const ShadingOptions& shading, const char* progress_label) {
  camera.Check();
  return RenderRows(scene, camera.width, camera.height, shading, progress_label, 1, RowSet{},
                    [&](double x, double y) { return std::make_pair(camera.PixelRay(x, y), 1.0); });
}

}  // namespace rayset::scene
