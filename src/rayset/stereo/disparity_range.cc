#include "rayset/stereo/disparity_range.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset::stereo {

void DisparityRangeOptions::Check() const {
  CheckInput(max_features > 0 && min_support > 0 && min_matches > 0,
             "disparity range: feature count {}, support {} and minimum matches {} must be "
             "positive",
             max_features, min_support, min_matches);
  CheckInput(
      ratio > 0 && ratio <= 1 && min_score < 1 && outlier_fraction >= 0 && outlier_fraction < 0.5,
      "disparity range: ratio {} must lie in (0, 1], the score {} below 1 and the outlier "
      "fraction {} in [0, 0.5)",
      ratio, min_score, outlier_fraction);
  CheckInput(max_row_offset_px >= 0 && margin_px >= 0 && margin_fraction >= 0,
             "disparity range: row offset {}, margin {} px and margin fraction {} must not be "
             "negative",
             max_row_offset_px, margin_px, margin_fraction);
}

std::string DisparityRangeEstimate::Describe() const {
  return fmt::format("disparity range {}–{} px from {} sparse matches ({:.1f}–{:.1f} px)",
                     min_disparity, max_disparity, matches, low_px, high_px);
}

namespace {

cv::Mat Gray(const ImageU8& image) {
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(ToMat(image), gray, cv::COLOR_RGB2GRAY);
  else
    ToMat(image).copyTo(gray);
  return gray;
}

// The best match of `from`'s patch round (x, y) along the rows y ± row_offset of `to`, its
// centre's columns in [first, last]: normalised cross-correlation over the patch. Returns the
// column (−1 when none passes): the best score must reach min_score and beat every score
// farther than 2 px from it by the ratio test on 1 − score.
int BestAlongRows(const cv::Mat& from, const cv::Mat& to, int x, int y, int radius, int row_offset,
                  int first, int last, const DisparityRangeOptions& options) {
  const int top = std::max(y - radius - row_offset, 0);
  const int bottom = std::min(y + radius + row_offset + 1, to.rows);
  first = std::max(first, radius);
  last = std::min(last, to.cols - radius - 1);
  if (last < first || bottom - top < 2 * radius + 1) return -1;
  const cv::Mat patch = from(cv::Rect(x - radius, y - radius, 2 * radius + 1, 2 * radius + 1));
  const cv::Mat strip =
      to(cv::Rect(first - radius, top, last - first + 2 * radius + 1, bottom - top));
  cv::Mat scores;
  cv::matchTemplate(strip, patch, scores, cv::TM_CCOEFF_NORMED);
  // The best score of each column over the rows.
  std::vector<float> column(std::size_t(scores.cols), -1.f);
  for (int r = 0; r < scores.rows; ++r)
    for (int c = 0; c < scores.cols; ++c)
      column[std::size_t(c)] = std::max(column[std::size_t(c)], scores.at<float>(r, c));
  const int best = int(std::max_element(column.begin(), column.end()) - column.begin());
  float second = -1.f;
  for (int c = 0; c < int(column.size()); ++c)
    if (std::abs(c - best) > 2) second = std::max(second, column[std::size_t(c)]);
  const float score = column[std::size_t(best)];
  if (!(score >= options.min_score) || !(1 - score < options.ratio * (1 - second))) return -1;
  return first + best;
}

// Corners spread over the whole image: the strongest (Shi–Tomasi, the smaller eigenvalue of
// the structure tensor) of each cell of a grid of about `count` cells, where it is not flat. The
// strongest corners of the image alone would sit on one textured surface and miss the others'
// disparities (on Aloe, 97 % on the backdrop and none on the nearer leaves). Only where `valid`
// (when given) is non-zero.
std::vector<cv::Point> SpreadCorners(const cv::Mat& gray, const cv::Mat& valid, int count) {
  cv::Mat strength;
  cv::cornerMinEigenVal(gray, strength, 5);
  if (!valid.empty()) strength.setTo(0, valid == 0);
  double global_max = 0;
  cv::minMaxLoc(strength, nullptr, &global_max);
  const double side = std::max(4.0, std::sqrt(double(gray.cols) * gray.rows / count));
  std::vector<cv::Point> corners;
  for (double y0 = 0; y0 < gray.rows; y0 += side)
    for (double x0 = 0; x0 < gray.cols; x0 += side) {
      const cv::Rect cell(int(x0), int(y0), std::min(int(side), gray.cols - int(x0)),
                          std::min(int(side), gray.rows - int(y0)));
      if (cell.width <= 0 || cell.height <= 0) continue;
      double max = 0;
      cv::Point at;
      cv::minMaxLoc(strength(cell), nullptr, &max, nullptr, &at);
      if (max > 1e-3 * global_max && max > 0) corners.push_back(at + cell.tl());
    }
  return corners;
}

}  // namespace

std::vector<float> SparseMatchDisparities(const RectifiedPairView& pair,
                                          const DisparityRangeOptions& options) {
  options.Check();
  CheckInput(
      pair.left->width() == pair.right->width() && pair.left->height() == pair.right->height(),
      "disparity range: the pair's images are {}x{} and {}x{}", pair.left->width(),
      pair.left->height(), pair.right->width(), pair.right->height());
  const cv::Mat left = Gray(*pair.left), right = Gray(*pair.right);
  // Patches of 7 × 7 to 11 × 11 pixels, smaller in small images.
  const int radius = std::clamp(std::min(left.cols, left.rows) / 24, 3, 5);
  const int rows = int(std::ceil(options.max_row_offset_px));
  std::vector<float> disparities;
  cv::Mat valid;
  if (pair.left_valid != nullptr) {
    // Corners whose patch (and the corner detector's window) lies wholly inside the data.
    cv::erode(ToMat(*pair.left_valid), valid,
              cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * radius + 5, 2 * radius + 5)));
  }
  for (const cv::Point& corner : SpreadCorners(left, valid, options.max_features)) {
    const int x = corner.x, y = corner.y;
    if (x < radius || y < radius || x >= left.cols - radius || y >= left.rows - radius) continue;
    // Left to right: x_right = x − d ≤ x; then back, which must return to x.
    const int xr = BestAlongRows(left, right, x, y, radius, rows, 0, x, options);
    if (xr < 0) continue;
    const int back = BestAlongRows(right, left, xr, y, radius, rows, xr, left.cols - 1, options);
    if (back < 0 || std::abs(back - x) > 1) continue;
    disparities.push_back(float(x - xr));
  }
  return disparities;
}

DisparityRangeEstimate EstimateDisparityRange(const std::vector<RectifiedPairView>& pairs,
                                              int largest_allowed,
                                              const DisparityRangeOptions& options) {
  options.Check();
  std::vector<float> d;
  for (const RectifiedPairView& pair : pairs) {
    const std::vector<float> found = SparseMatchDisparities(pair, options);
    d.insert(d.end(), found.begin(), found.end());
  }
  CheckInput(int(d.size()) >= options.min_matches,
             "too little texture to find the disparity range: {} sparse matches between the "
             "views, at least {} needed (give the range, e.g. --max-disp N)",
             d.size(), options.min_matches);
  std::sort(d.begin(), d.end());
  // The extremes with support: past the trimmed ends, the first and last value with
  // min_support − 1 others within 1 px on the inner side.
  const std::size_t k = std::min<std::size_t>(std::size_t(options.min_support), d.size()) - 1;
  const std::size_t trimmed = std::size_t(options.outlier_fraction * double(d.size()));
  std::size_t lo = trimmed, hi = d.size() - 1 - trimmed;
  while (lo + k < d.size() && d[lo + k] - d[lo] > 1) ++lo;
  while (hi >= k && d[hi] - d[hi - k] > 1) --hi;
  if (lo + k >= d.size() || hi < k || lo > hi) lo = trimmed, hi = d.size() - 1 - trimmed;
  DisparityRangeEstimate estimate;
  estimate.matches = std::int64_t(d.size());
  estimate.low_px = d[lo];
  estimate.high_px = d[hi];
  const auto margin = [&](double v) { return options.margin_px + options.margin_fraction * v; };
  estimate.min_disparity =
      std::clamp(int(std::floor(estimate.low_px - margin(estimate.low_px))), 0, largest_allowed);
  estimate.max_disparity = std::clamp(int(std::ceil(estimate.high_px + margin(estimate.high_px))),
                                      estimate.min_disparity, largest_allowed);
  return estimate;
}

RangeEndCounts CountRangeEnds(const std::vector<ImageF>& maps, int min_disparity,
                              int max_disparity) {
  RangeEndCounts counts;
  for (const ImageF& map : maps)
    for (int y = 0; y < map.height(); ++y) {
      const float* row = map.row(y);
      for (int x = 0; x < map.width() * map.channels(); ++x) {
        if (!std::isfinite(row[x])) continue;
        ++counts.values;
        counts.at_min += min_disparity > 0 && row[x] <= min_disparity + 1;
        counts.at_max += row[x] >= max_disparity - 1;
      }
    }
  return counts;
}

std::vector<std::string> RangeEndWarnings(const RangeEndCounts& counts, int min_disparity,
                                          int max_disparity, double fraction) {
  std::vector<std::string> lines;
  if (counts.values == 0) return lines;
  const double at_max = double(counts.at_max) / double(counts.values);
  const double at_min = double(counts.at_min) / double(counts.values);
  if (at_max > fraction)
    lines.push_back(fmt::format(
        "warning: {:.1f} % of the matches lie at the range's end (disparity ≥ {} of {}–{}): the "
        "scene may need a larger --max-disp",
        100 * at_max, max_disparity - 1, min_disparity, max_disparity));
  if (at_min > fraction)
    lines.push_back(fmt::format(
        "warning: {:.1f} % of the matches lie at the range's start (disparity ≤ {} of {}–{}): "
        "the scene may need a smaller --min-disp",
        100 * at_min, min_disparity + 1, min_disparity, max_disparity));
  return lines;
}

}  // namespace rayset::stereo
