#include "rayset/render/plane_sweep.h"

#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::render {

void PlaneSweepOptions::Check() const {
  CheckInput(window_radius >= 0, "plane-sweep window radius {} must be non-negative",
             window_radius);
}

namespace {

// A sample that leaves a reference costs as much as the most different colours.
constexpr float kOutsideCost = 3.f;

// The cost of `ray` meeting the surface of disparity `disparity`: the colour variance over the
// references that see the point, plus the outside cost for each that does not; `mean` gets their
// weighted mean (equal weights if all weigh 0). Untouched where no reference sees the point.
float SweepCost(const FieldRay& ray, double disparity, float* mean) {
  if (!ray.in_field) return kOutsideCost;
  const double lambda = disparity / ray.kappa;
  if (lambda >= ray.lambda_max) return kOutsideCost;
  float colors[4][3];
  bool inside[4];
  int count = 0;
  double total = 0;
  for (int i = 0; i < ray.count; ++i) {
    const FieldRayReference& r = ray.refs[i];
    const double z = r.Depth(lambda);
    const double px = (r.ax * lambda + r.bx) / z, py = (r.ay * lambda + r.by) / z;
    inside[i] =
        z > 0 && px >= 0 && py >= 0 && px <= r.view->color.width() && py <= r.view->color.height();
    if (!inside[i]) continue;
    r.view->color.SampleBilinear(px, py, colors[i]);
    ++count;
    total += r.weight;
  }
  if (count == 0) return kOutsideCost;
  double average[3] = {0, 0, 0}, weighted[3] = {0, 0, 0};
  for (int i = 0; i < ray.count; ++i) {
    if (!inside[i]) continue;
    const double weight = total > 0 ? ray.refs[i].weight / total : 1.0 / count;
    for (int c = 0; c < 3; ++c) {
      average[c] += colors[i][c] / count;
      weighted[c] += weight * colors[i][c];
    }
  }
  double variance = 0;
  for (int i = 0; i < ray.count; ++i)
    if (inside[i])
      for (int c = 0; c < 3; ++c)
        variance += (colors[i][c] - average[c]) * (colors[i][c] - average[c]);
  for (int c = 0; c < 3; ++c) mean[c] = float(weighted[c]);
  return float((variance + kOutsideCost * (ray.count - count)) / ray.count);
}

// Where the windowed cost of this disparity beats the best so far, the pixel takes its colour.
void KeepLowerCost(const cv::Mat& windowed, const ImageF& mean, cv::Mat& best, ImageF& out) {
  ParallelFor(0, out.height(), [&](std::int64_t y) {
    const float* windowed_row = windowed.ptr<float>(int(y));
    float* best_row = best.ptr<float>(int(y));
    const float* mean_row = mean.row(int(y));
    float* out_row = out.row(int(y));
    for (int x = 0; x < out.width(); ++x) {
      if (!(windowed_row[x] < best_row[x])) continue;
      best_row[x] = windowed_row[x];
      for (int c = 0; c < 3; ++c) out_row[3 * x + c] = mean_row[3 * x + c];
    }
  });
}

}  // namespace

ImageF RenderPlaneSweep(const CameraField& field, const PinholeCamera& camera,
                        const DisparityRange& range, const PlaneSweepOptions& options,
                        ImageU8* no_data) {
  options.Check();
  const int w = camera.width(), h = camera.height();
  const FieldRayBuilder builder(field, camera);
  std::vector<FieldRay> rays(std::size_t(w) * h);
  ParallelFor(0, h, [&](std::int64_t y) { builder.Row(int(y), rays.data() + y * w); });
  const int levels = std::max(1, int(std::ceil(range.max_px - range.min_px))) + 1;
  const int window = 2 * options.window_radius + 1;
  cv::Mat cost(h, w, CV_32F), windowed(h, w, CV_32F), best(h, w, CV_32F);
  best.setTo(std::numeric_limits<float>::infinity());
  ImageF mean(w, h, 3, 0.f), out(w, h, 3, 0.f);
  for (int level = 0; level < levels; ++level) {
    const double disparity =
        range.max_px - (range.max_px - range.min_px) * level / std::max(1, levels - 1);
    ParallelFor(0, h, [&](std::int64_t y) {
      float* cost_row = cost.ptr<float>(int(y));
      float* mean_row = mean.row(int(y));
      for (int x = 0; x < w; ++x)
        cost_row[x] = SweepCost(rays[std::size_t(y) * w + x], disparity, mean_row + 3 * x);
    });
    cv::boxFilter(cost, windowed, CV_32F, cv::Size(window, window), cv::Point(-1, -1), true,
                  cv::BORDER_REPLICATE);
    KeepLowerCost(windowed, mean, best, out);
  }
  if (no_data != nullptr) {
    *no_data = ImageU8(w, h, 1, 0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (!rays[std::size_t(y) * w + x].in_field) {
          no_data->at(x, y) = 1;
          for (int c = 0; c < 3; ++c) out.at(x, y, c) = 0;
        }
  }
  return out;
}

}  // namespace rayset::render
