#include "rayset/stereo/relaxation.h"

#include <limits>

#include "rayset/core/parallel.h"
#include "rayset/stereo/reliability_dp.h"

namespace rayset::stereo {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

struct RowWorkspace {
  ReliabilityDp dp;
  std::vector<float> left_rel, right_rel;
  std::vector<DisparityIndex> left_path, right_path;
  std::vector<int> new_matches;  // left pixels
};
}  // namespace

BinocularRelaxation::BinocularRelaxation(CostVolume disparity_space, float occlusion_cost,
                                         int reliability_tolerance)
    : space_(std::move(disparity_space)),
      right_space_(space_.width(), space_.height(), space_.min_disparity(),
                   space_.num_disparities()),
      occlusion_cost_(occlusion_cost),
      tolerance_(reliability_tolerance),
      left_(space_.width(), space_.height(), 1, kNoDisparity),
      right_(space_.width(), space_.height(), 1, kNoDisparity),
      left_reliability_(space_.width(), space_.height(), 1, kInf),
      right_reliability_(space_.width(), space_.height(), 1, kInf),
      row_changed_(space_.height(), 1) {
  ParallelFor(0, space_.height(), [&](std::int64_t y) {
    space_.SkewedRow(int(y), occlusion_cost_, right_space_.row(int(y)));
  });
}

std::int64_t BinocularRelaxation::Iterate(float discontinuity_cost, float reliability_threshold) {
  if (discontinuity_cost != last_discontinuity_cost_ || reliability_threshold != last_threshold_)
    std::fill(row_changed_.begin(), row_changed_.end(), 1);
  last_discontinuity_cost_ = discontinuity_cost;
  last_threshold_ = reliability_threshold;
  std::vector<int> added(space_.height(), 0);
  ParallelFor(0, space_.height(), [&](std::int64_t y) {
    if (!row_changed_[y]) return;
    added[y] = IterateRow(int(y), discontinuity_cost, reliability_threshold);
    row_changed_[y] = added[y] > 0;
  });
  std::int64_t total = 0;
  for (const int n : added) total += n;
  return total;
}

DisparityIndexImage BinocularRelaxation::CompleteLeft(float discontinuity_cost,
                                                      ImageF& reliability) const {
  DisparityIndexImage full(space_.width(), space_.height(), 1, kNoDisparity);
  reliability = ImageF(space_.width(), space_.height(), 1);
  ParallelFor(0, space_.height(), [&](std::int64_t y) {
    thread_local ReliabilityDp dp;
    dp.Solve(space_.row(int(y)), space_.width(), space_.num_disparities(), discontinuity_cost,
             left_.row(int(y)), full.row(int(y)), reliability.row(int(y)), tolerance_);
  });
  return full;
}

int BinocularRelaxation::IterateRow(int y, float discontinuity_cost, float reliability_threshold) {
  thread_local RowWorkspace ws;
  const int width = space_.width(), num_d = space_.num_disparities();
  const int d_min = space_.min_disparity();
  float* row = space_.row(y);
  float* right_row = right_space_.row(y);
  DisparityIndex* left = left_.row(y);
  DisparityIndex* right = right_.row(y);

  // Step 1: suggestions in the left view, then in the right view, whose pixel q at index k is
  // left pixel q + d_k.
  ws.left_path.resize(width);
  ws.right_path.resize(width);
  ws.left_rel.resize(width);
  ws.right_rel.resize(width);
  ws.dp.Solve(row, width, num_d, discontinuity_cost, left, ws.left_path.data(), ws.left_rel.data(),
              tolerance_);
  ws.dp.Solve(right_row, width, num_d, discontinuity_cost, right, ws.right_path.data(),
              ws.right_rel.data(), tolerance_);

  // Step 2: strong consistency. A new left match <x, k> is confirmed when the right pixel
  // q = x − d_k suggests the same match; confirmed pixels are ground control points already.
  ws.new_matches.clear();
  for (int x = 0; x < width; ++x) {
    if (left[x] != kNoDisparity || ws.left_rel[x] < reliability_threshold) continue;
    const int k = ws.left_path[x];
    const int q = x - d_min - k;
    if (q < 0 || right[q] != kNoDisparity || ws.right_rel[q] < reliability_threshold ||
        ws.right_path[q] != k)
      continue;
    ws.new_matches.push_back(x);
  }
  for (const int x : ws.new_matches) {
    const int k = ws.left_path[x], q = x - d_min - k;
    left[x] = DisparityIndex(k);
    right[q] = DisparityIndex(k);
    left_reliability_.row(y)[x] = ws.left_rel[x];
    right_reliability_.row(y)[q] = ws.right_rel[q];
  }

  // Step 3: weak consistency. Occlusion zones first, inhibition zones second, so that a cell
  // both inhibited and occluded by this iteration's matches, or inhibited before, stays +inf.
  // Every cell <x, j> is written in both layouts; right pixel x − d_j < 0 has no cell.
  const auto update = [&](int x, int j, bool inhibit) {
    float& cell = row[std::size_t(x) * num_d + j];
    cell = inhibit ? kInf : (cell < kInf ? occlusion_cost_ : kInf);
    const int q = x - d_min - j;
    if (q >= 0) right_row[std::size_t(q) * num_d + j] = cell;
  };
  for (const bool inhibit : {false, true}) {
    for (const int x : ws.new_matches) {
      const int k = ws.left_path[x], q = x - d_min - k;
      const int k_begin = inhibit ? k + 1 : 0, k_end = inhibit ? num_d : k;
      for (int j = k_begin; j < k_end; ++j) {
        update(x, j, inhibit);         // left pixel x
        const int xr = q + d_min + j;  // right pixel q; beyond the row its cost stays
        if (xr < width) update(xr, j, inhibit);
      }
    }
  }
  return int(ws.new_matches.size());
}

}  // namespace rayset::stereo
