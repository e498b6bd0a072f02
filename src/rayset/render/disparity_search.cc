#include "rayset/render/disparity_search.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/error.h"

namespace rayset {

void DisparitySearchOptions::Check() const {
  CheckInput(std::isfinite(threshold) && threshold > 0,
             "rubber-sheet threshold {} must be positive", threshold);
  CheckInput(std::isfinite(coincidence_px) && coincidence_px >= 0,
             "coincidence tolerance {} px must be non-negative", coincidence_px);
}

namespace {

// The smallest depth (in the view, relative to |d̂|) a sample may have: the image plane of
// 6.2.2 lies in front of every scene point.
constexpr double kMinDepth = 1e-6;

// Clips [lo, hi] to the λ where the view sees X(λ) in front of it; false when empty.
bool ClipVisible(const FieldRayReference& ref, double* lo, double* hi) {
  if (ref.Depth(*lo) <= kMinDepth) {
    if (ref.az <= 0) return false;
    *lo = (kMinDepth - ref.bz) / ref.az;
  }
  if (ref.Depth(*hi) <= kMinDepth) {
    if (ref.az >= 0) return false;
    *hi = (kMinDepth - ref.bz) / ref.az;
  }
  return *lo < *hi;
}

struct Crossing {
  double disparity_px;  // D of the crossing point
  double x, y;          // where it lies in the view
};

// Fig. 6-9 in one reference: the first zero crossing of F between λ = hi and λ = lo.
bool SearchReference(const FieldRayReference& ref, double kappa, double lo, double hi,
                     double threshold_px, Crossing* out) {
  if (!ClipVisible(ref, &lo, &hi)) return false;
  const double depth_hi = ref.Depth(hi), depth_lo = ref.Depth(lo);
  const double x0 = (ref.ax * hi + ref.bx) / depth_hi, y0 = (ref.ay * hi + ref.by) / depth_hi;
  const double x1 = (ref.ax * lo + ref.bx) / depth_lo, y1 = (ref.ay * lo + ref.by) / depth_lo;
  const double sigma0 = ref.disparity_scale * hi / depth_hi;
  const double sigma1 = ref.disparity_scale * lo / depth_lo;
  // Pixel positions and the view's inverse depth are both linear along the epipolar segment
  // b_u m_u, so one-pixel steps are uniform in both.
  const int steps = std::max(1, int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
  const double dx = (x1 - x0) / steps, dy = (y1 - y0) / steps, dsigma = (sigma1 - sigma0) / steps;
  const ImageF& map = ref.view->disparity;
  const int w = map.width(), h = map.height();
  const float* data = map.row(0);
  const std::ptrdiff_t stride = map.row_stride();
  bool previous_valid = false;
  double f_previous = 0, d_previous = 0;
  for (int k = 0; k <= steps; ++k) {
    const double x = x0 + k * dx, y = y0 + k * dy, sigma = sigma0 + k * dsigma;
    const int ix = int(std::floor(x)), iy = int(std::floor(y));
    if (ix < 0 || iy < 0 || ix >= w || iy >= h) {
      previous_valid = false;
      continue;
    }
    const double d = data[iy * stride + ix];
    if (!std::isfinite(d)) {
      previous_valid = false;
      continue;
    }
    // Eq. 6-13 / 6-16: F_u(p_u) = δ_u(p_u) − (the ray's disparity at p_u).
    const double f = d - sigma;
    if (previous_valid && f_previous < 0 && f >= 0 && std::abs(d - d_previous) <= threshold_px) {
      const double alpha = f_previous / (f_previous - f);
      const double s = (sigma0 + (k - 1 + alpha) * dsigma) / ref.disparity_scale;
      out->disparity_px = kappa * ref.LambdaFromInverseDepth(s);
      out->x = x0 + (k - 1 + alpha) * dx;
      out->y = y0 + (k - 1 + alpha) * dy;
      return true;
    }
    previous_valid = true;
    f_previous = f;
    d_previous = d;
  }
  return false;
}

}  // namespace

bool DisparitySearchRay(const FieldRay& ray, const DisparityRange& range,
                        const DisparitySearchOptions& options, float* rgb) {
  const double threshold_px = options.threshold * range.max_px;
  const double lo = range.min_px / ray.kappa;
  const double hi = std::min(range.max_px / ray.kappa, ray.lambda_max);
  Crossing found[4];
  bool has[4] = {false, false, false, false};
  double best = -1;
  for (int i = 0; i < ray.count; ++i) {
    // Only crossings in front of the coincidence band of the best so far can matter.
    const double stop = std::max(lo, (best - options.coincidence_px) / ray.kappa);
    if (stop >= hi) continue;
    has[i] = SearchReference(ray.refs[i], ray.kappa, stop, hi, threshold_px, &found[i]);
    if (has[i]) best = std::max(best, found[i].disparity_px);
  }
  if (best < 0) return false;
  float sum[3] = {0, 0, 0};
  double total = 0;
  for (int i = 0; i < ray.count; ++i) {
    if (!has[i] || found[i].disparity_px < best - options.coincidence_px) continue;
    float color[3];
    ray.refs[i].view->color.SampleBilinear(found[i].x, found[i].y, color);
    const double weight = ray.refs[i].weight + 1e-6;
    for (int c = 0; c < 3; ++c) sum[c] += float(weight * color[c]);
    total += weight;
  }
  for (int c = 0; c < 3; ++c) rgb[c] = float(sum[c] / total);
  return true;
}

}  // namespace rayset
