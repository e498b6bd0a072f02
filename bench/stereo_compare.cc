// Middlebury Aloe at half size (641×555, disparities 16–111): reliability-based matching against
// OpenCV's StereoSGBM on the density–error curve, 2 threads each, measured in the same run.
// Region: known-GT pixels with x ≥ 111. Prints a table (times: medians of 3 runs), then the times
// of SGBM and of both default modes measured in turn, and draws both curves into PLOT.png.
//   stereo_compare [DATA_DIR] [PLOT.png]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/core/image.h"
#include "rayset/core/parallel.h"
#include "rayset/stereo/metrics.h"
#include "rayset/stereo/unambiguous_matching.h"

namespace {

using rayset::ImageF;
using rayset::stereo::DisparityMetrics;

constexpr int kMinD = 16, kMaxD = 111;

struct Point {
  std::string label;
  DisparityMetrics metrics;
  double ms;
};

template <typename F>
double MedianMs(int runs, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

ImageF SgbmDisparity(const cv::Mat& left_bgr, const cv::Mat& right_bgr, int uniqueness,
                     double& ms) {
  auto sgbm = cv::StereoSGBM::create(kMinD, kMaxD - kMinD + 1, 5, 8 * 3 * 25, 32 * 3 * 25, 0, 0,
                                     uniqueness, 100, 32, cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat raw;
  ms = MedianMs(3, [&] { sgbm->compute(left_bgr, right_bgr, raw); });
  ImageF out(raw.cols, raw.rows, 1);
  for (int y = 0; y < raw.rows; ++y)
    for (int x = 0; x < raw.cols; ++x) {
      const short v = raw.at<short>(y, x);
      out.at(x, y) = v < kMinD * 16 ? INFINITY : float(v) / 16.0f;
    }
  return out;
}

void DrawPlot(const std::vector<Point>& ours, const std::vector<Point>& sgbm,
              const std::string& path) {
  const int w = 720, h = 480, m = 60;
  cv::Mat plot(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const double d_lo = 0.2, d_hi = 1.0, e_hi = 0.06;  // density on x, error on y
  auto to_px = [&](const DisparityMetrics& metrics) {
    return cv::Point(int(m + (metrics.density() - d_lo) / (d_hi - d_lo) * (w - 2 * m)),
                     int(h - m - metrics.error() / e_hi * (h - 2 * m)));
  };
  cv::rectangle(plot, {m, m}, {w - m, h - m}, cv::Scalar(0, 0, 0));
  for (int i = 0; i <= 8; ++i)
    cv::putText(plot, cv::format("%.0f%%", 100 * (d_lo + i * (d_hi - d_lo) / 8)),
                {m + i * (w - 2 * m) / 8 - 15, h - m + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0));
  for (int i = 0; i <= 6; ++i)
    cv::putText(plot, cv::format("%.0f%%", 100 * i * e_hi / 6),
                {m - 40, h - m - i * (h - 2 * m) / 6 + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0));
  cv::putText(plot, "density (known-GT pixels with a value, x >= 111)", {w / 2 - 170, h - 15},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
  cv::putText(plot, "error among given (|d-gt|>1)", {m, m - 25}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0));
  const auto curve = [&](const std::vector<Point>& points, const cv::Scalar& colour,
                         const std::string& name, int legend_y) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      cv::circle(plot, to_px(points[i].metrics), 4, colour, cv::FILLED);
      if (i > 0) cv::line(plot, to_px(points[i - 1].metrics), to_px(points[i].metrics), colour, 2);
    }
    cv::line(plot, {w - m - 200, legend_y}, {w - m - 170, legend_y}, colour, 2);
    cv::putText(plot, name, {w - m - 160, legend_y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour);
  };
  curve(ours, cv::Scalar(200, 60, 0), "reliability-based", m + 20);
  curve(sgbm, cv::Scalar(0, 0, 220), "StereoSGBM (uniq. 60..10)", m + 40);
  cv::imwrite(path, plot);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "/usr/share/doc/opencv-doc/examples/data";
  const std::string plot_path = argc > 2 ? argv[2] : "stereo_curve.png";
  cv::Mat l = cv::imread(dir + "/aloeL.jpg"), r = cv::imread(dir + "/aloeR.jpg");
  cv::Mat g = cv::imread(dir + "/aloeGT.png", cv::IMREAD_GRAYSCALE);
  if (l.empty() || r.empty() || g.empty()) {
    std::fprintf(stderr, "stereo_compare: cannot read Aloe from %s\n", dir.c_str());
    return 2;
  }
  const cv::Size half(l.cols / 2, l.rows / 2);
  cv::resize(l, l, half, 0, 0, cv::INTER_AREA);
  cv::resize(r, r, half, 0, 0, cv::INTER_AREA);
  // GT/2 at half size; nearest keeps unknown (0) pixels unknown.
  cv::Mat gf;
  g.convertTo(gf, CV_32F, 0.5);
  cv::resize(gf, gf, half, 0, 0, cv::INTER_NEAREST);
  const ImageF gt = rayset::FromMat<float>(gf);
  cv::setNumThreads(2);
  rayset::SetNumThreads(2);

  std::vector<Point> sgbm;
  for (int u = 60; u >= 10; u -= 5) {
    double ms = 0;
    const ImageF d = SgbmDisparity(l, r, u, ms);
    sgbm.push_back({"SGBM uniqueness " + std::to_string(u),
                    rayset::stereo::EvaluateDisparity(d, gt, kMaxD), ms});
  }

  cv::Mat l_rgb, r_rgb;
  cv::cvtColor(l, l_rgb, cv::COLOR_BGR2RGB);
  cv::cvtColor(r, r_rgb, cv::COLOR_BGR2RGB);
  const auto left = rayset::FromMat<std::uint8_t>(l_rgb),
             right = rayset::FromMat<std::uint8_t>(r_rgb);
  rayset::stereo::UnambiguousMatchingOptions options;
  options.cost.min_disparity = kMinD;
  options.cost.max_disparity = kMaxD;
  std::vector<Point> ours;
  // The curve: the thesis schedule λ = 0, 1, 2 cut after 1, 2, 3 stages, then longer schedules.
  const std::vector<std::vector<float>> schedules = {
      {0}, {0, 1}, {0, 1, 2}, {0, 1, 2, 4}, {0, 1, 2, 4, 8}};
  for (const auto& schedule : schedules) {
    options.schedule.discontinuity_costs = schedule;
    rayset::stereo::StereoResult result;
    const double ms = MedianMs(3, [&] { result = MatchUnambiguous(left, right, options); });
    std::string label = "unambiguous lambda";
    for (const float lambda : schedule) label += cv::format(" %g", lambda);
    ours.push_back(
        {label, rayset::stereo::EvaluateDisparity(result.left_disparity_px, gt, kMaxD), ms});
  }
  // The dense mode with its default schedule (λ = 0, one iteration, threshold 1) and with the
  // unambiguous mode's (λ = 0, 1, 2, threshold 2).
  rayset::stereo::DenseMatchingOptions dense;
  dense.unambiguous.cost = options.cost;
  rayset::stereo::DenseMatchingOptions dense_thesis = dense;
  dense_thesis.unambiguous.schedule = rayset::stereo::UnambiguousMatchingOptions().schedule;
  const auto dense_point = [&](const rayset::stereo::DenseMatchingOptions& o,
                               const std::string& schedule) {
    rayset::stereo::StereoResult result;
    const double ms = MedianMs(3, [&] { result = MatchDense(left, right, o); });
    return Point{
        "dense (" + schedule + ", fill " + cv::format("%g", o.fill_discontinuity_cost) + ")",
        rayset::stereo::EvaluateDisparity(result.left_disparity_px, gt, kMaxD), ms};
  };
  const Point dense_points[] = {dense_point(dense, "default: lambda 0, 1 iteration, threshold 1"),
                                dense_point(dense_thesis, "lambda 0 1 2, up to 8 iterations")};

  std::printf(
      "| method | density | error | bad-1 | bad-2 | time (ms) |\n|---|---|---|---|---|---|\n");
  const auto row = [](const Point& p) {
    std::printf("| %s | %.2f%% | %.2f%% | %.2f%% | %.2f%% | %.0f |\n", p.label.c_str(),
                100 * p.metrics.density(), 100 * p.metrics.error(), 100 * p.metrics.bad1_rate(),
                100 * p.metrics.bad2_rate(), p.ms);
  };
  for (const Point& p : sgbm) row(p);
  for (const Point& p : ours) row(p);
  for (const Point& p : dense_points) row(p);

  // The peer ratios: SGBM (uniqueness 10), the default unambiguous mode and both dense variants
  // in turn, 7 times, so that a change in the machine's speed during the run (a shared host)
  // affects all alike. Each is run once untimed first: the other's idle workers (OpenCV's TBB,
  // our OpenMP) spin for a while after a parallel region and would take cores from it.
  auto peer = cv::StereoSGBM::create(kMinD, kMaxD - kMinD + 1, 5, 8 * 3 * 25, 32 * 3 * 25, 0, 0, 10,
                                     100, 32, cv::StereoSGBM::MODE_SGBM_3WAY);
  options.schedule.discontinuity_costs = {0, 1, 2};
  std::vector<double> sgbm_ms, unambiguous_ms, dense_runs_ms, dense_thesis_ms;
  cv::Mat raw;
  const auto second_run = [](auto&& f) {
    f();
    return MedianMs(1, f);
  };
  for (int i = 0; i < 7; ++i) {
    sgbm_ms.push_back(second_run([&] { peer->compute(l, r, raw); }));
    unambiguous_ms.push_back(second_run([&] { MatchUnambiguous(left, right, options); }));
    dense_runs_ms.push_back(second_run([&] { MatchDense(left, right, dense); }));
    dense_thesis_ms.push_back(second_run([&] { MatchDense(left, right, dense_thesis); }));
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double peer_ms = median(sgbm_ms);
  std::printf(
      "\nalternated, medians of 7: SGBM (uniqueness 10) %.1f ms, unambiguous %.1f ms (%.2fx), "
      "dense %.1f ms (%.2fx), dense with lambda 0 1 2 %.1f ms (%.2fx)\n",
      peer_ms, median(unambiguous_ms), median(unambiguous_ms) / peer_ms, median(dense_runs_ms),
      median(dense_runs_ms) / peer_ms, median(dense_thesis_ms), median(dense_thesis_ms) / peer_ms);
  DrawPlot(ours, sgbm, plot_path);
  std::printf("plot: %s\n", plot_path.c_str());
  return 0;
}
