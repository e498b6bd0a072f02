#include "rayset/render/color_matching.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rayset::render {

bool ColorMatchRay(const FieldRay& ray, const DisparityRange& range, float* rgb) {
  const double lo = range.min_px / ray.kappa;
  const double hi = std::min(range.max_px / ray.kappa, ray.lambda_max);
  if (!(lo < hi)) return false;
  // Steps: the longest epipolar segment, in pixels.
  double longest = 0;
  for (int i = 0; i < ray.count; ++i) {
    const FieldRayReference& r = ray.refs[i];
    const double zh = r.Depth(hi), zl = r.Depth(lo);
    if (zh <= 0 || zl <= 0) continue;
    longest = std::max({longest, std::abs((r.ax * hi + r.bx) / zh - (r.ax * lo + r.bx) / zl),
                        std::abs((r.ay * hi + r.by) / zh - (r.ay * lo + r.by) / zl)});
  }
  const int steps = std::max(1, int(std::ceil(longest)));
  double best_error = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) {
    const double lambda = hi + (lo - hi) * k / steps;
    float colors[4][3];
    double total = 0;
    bool complete = true;
    for (int i = 0; i < ray.count && complete; ++i) {
      const FieldRayReference& r = ray.refs[i];
      if (r.weight <= 0) continue;
      const double z = r.Depth(lambda);
      const double x = (r.ax * lambda + r.bx) / z, y = (r.ay * lambda + r.by) / z;
      const ImageF& image = r.view->color;
      if (!(z > 0 && x >= 0 && y >= 0 && x <= image.width() && y <= image.height())) {
        complete = false;
        break;
      }
      image.SampleBilinear(x, y, colors[i]);
      total += r.weight;
    }
    if (!complete || total <= 0) continue;
    double mean[3] = {0, 0, 0};
    for (int i = 0; i < ray.count; ++i)
      if (ray.refs[i].weight > 0)
        for (int c = 0; c < 3; ++c) mean[c] += ray.refs[i].weight * colors[i][c];
    for (double& m : mean) m /= total;
    double error = 0;
    for (int i = 0; i < ray.count; ++i) {
      if (ray.refs[i].weight <= 0) continue;
      const double d0 = colors[i][0] - mean[0], d1 = colors[i][1] - mean[1],
                   d2 = colors[i][2] - mean[2];
      error += ray.refs[i].weight * std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    }
    if (error < best_error) {
      best_error = error;
      for (int c = 0; c < 3; ++c) rgb[c] = float(mean[c]);
    }
  }
  return std::isfinite(best_error);
}

}  // namespace rayset::render
