#include "rayset/occm/occm_evaluation.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/error.h"
#include "rayset/core/image_metrics.h"
#include "rayset/core/io/image_io.h"

namespace rayset::occm {

OccmViewComparison CompareOccmViewWithRayTracing(const scene::Scene& scene, int object_id,
                                                 const PinholeCamera& camera,
                                                 const render::OccmView& view,
                                                 const scene::ShadingOptions& shading,
                                                 int supersampling) {
  CheckInput(supersampling >= 1, "supersampling {} is below 1", supersampling);
  const int width = camera.width(), height = camera.height(), n = supersampling;
  CheckInput(view.color.width() == width && view.color.height() == height &&
                 view.mask.width() == width && view.mask.height() == height,
             "the OCCM view is not {}x{}", width, height);
  Intrinsics fine = camera.intrinsics();
  CheckInput(!fine.has_distortion(), "the comparison needs an ideal pinhole");
  fine.width *= n;
  fine.height *= n;
  fine.fx *= n;
  fine.fy *= n;
  fine.cx *= n;
  fine.cy *= n;
  const scene::RenderedView traced =
      scene::RenderPinhole(scene, PinholeCamera(fine, camera.world_from_cam()), shading);
  ImageF truth(width, height, 3, 0.f);
  ImageU8 truth_mask(width, height, 1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      int hits = 0;
      Vec3 sum = Vec3::Zero();
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          if (traced.object_id.at(x * n + sx, y * n + sy) != object_id) continue;
          ++hits;
          for (int ch = 0; ch < 3; ++ch) sum[ch] += traced.color.at(x * n + sx, y * n + sy, ch);
        }
      }
      truth_mask.at(x, y) = 2 * hits >= n * n ? 255 : 0;
      for (int ch = 0; ch < 3; ++ch) truth.at(x, y, ch) = hits > 0 ? float(sum[ch] / hits) : 0.f;
    }
  }
  const ImageU8 truth8 = LinearToSrgb8(truth);
  OccmViewComparison result;
  ImageU8 both_mask(width, height, 1, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool in_truth = truth_mask.at(x, y) != 0, in_view = view.mask.at(x, y) != 0;
      result.truth_pixels += in_truth;
      result.occm_pixels += in_view;
      result.both_pixels += in_truth && in_view;
      both_mask.at(x, y) = in_truth && in_view ? 255 : 0;
    }
  }
  result.psnr_db = ImagePsnrDb(truth8, view.color, &both_mask);
  result.silhouette_psnr_db = ImagePsnrDb(truth8, view.color, &truth_mask);
  const std::int64_t either = result.truth_pixels + result.occm_pixels - result.both_pixels;
  result.iou = either == 0 ? 1 : double(result.both_pixels) / double(either);
  return result;
}

}  // namespace rayset::occm
