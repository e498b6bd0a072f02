#include "rayset/render/drlf.h"

#include <cmath>
#include <vector>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/render/field_rays.h"

namespace rayset::render {

void DrlfOptions::Check() const {
  CheckInput(focal_depth > 0 && !std::isnan(focal_depth), "focal depth {} must be positive",
             focal_depth);
  CheckInput(std::isfinite(aperture) && aperture > 0, "aperture {} grid steps must be positive",
             aperture);
}

ImageF RenderDrlf(const CameraField& field, const PinholeCamera& camera, const DrlfOptions& options,
                  ImageU8* no_data) {
  options.Check();
  const FieldRayBuilder builder(field, camera);
  const int w = camera.width(), h = camera.height();
  ImageF out(w, h, 3, 0.f);
  if (no_data != nullptr) *no_data = ImageU8(w, h, 1, 0);
  const double focal_disparity = field.focal_px() * field.baseline() / options.focal_depth;
  const bool periodic = field.surface().periodic_columns();
  const int reach = int(std::ceil(options.aperture));
  ParallelFor(0, h, [&](std::int64_t y) {
    const FieldRay* rays = builder.Row(int(y));
    float* dst = out.row(int(y));
    for (int x = 0; x < w; ++x) {
      const FieldRay& ray = rays[x];
      double sum[3] = {0, 0, 0}, total = 0;
      if (ray.in_field) {
        const double lambda = focal_disparity / ray.kappa;
        const int u0 = int(std::floor(ray.u)), v0 = int(std::floor(ray.v));
        for (int row = v0 - reach + 1; row <= v0 + reach; ++row) {
          if (row < 0 || row >= field.rows()) continue;
          for (int col = u0 - reach + 1; col <= u0 + reach; ++col) {
            int c = col;
            if (periodic) c = ((col % field.columns()) + field.columns()) % field.columns();
            if (c < 0 || c >= field.columns()) continue;
            const double weight = DrlfApertureWeight(col - ray.u, row - ray.v, options.aperture);
            if (weight <= 0) continue;
            const FieldView& view = field.view(c, row);
            const FieldRayReference ref =
                builder.Reference(c, row, ray.crossing, ray.direction, float(weight));
            const double z = ref.Depth(lambda);
            if (z <= 0) continue;
            const double px = (ref.ax * lambda + ref.bx) / z, py = (ref.ay * lambda + ref.by) / z;
            if (!(px >= 0 && py >= 0 && px <= view.color.width() && py <= view.color.height()))
              continue;
            float color[3];
            view.color.SampleBilinear(px, py, color);
            for (int k = 0; k < 3; ++k) sum[k] += weight * color[k];
            total += weight;
          }
        }
      }
      if (total > 0) {
        for (int k = 0; k < 3; ++k) dst[3 * x + k] = float(sum[k] / total);
      } else if (no_data != nullptr) {
        no_data->at(x, int(y)) = 1;
      }
    }
  });
  return out;
}

}  // namespace rayset::render
