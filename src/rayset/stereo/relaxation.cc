#include "rayset/stereo/relaxation.h"

#include <algorithm>
#include <experimental/simd>
#include <limits>

#include "rayset/core/parallel.h"
#include "rayset/stereo/reliability_dp.h"

namespace rayset::stereo {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

namespace stdx = std::experimental;
using FloatV = stdx::native_simd<float>;
constexpr int kLanes = int(FloatV::size());

struct RowWorkspace {
  ReliabilityDp dp;
  std::vector<float> costs;                         // a range's updated disparity space
  std::vector<DisparityIndex> left_ext, right_rev;  // partner matches, see PartnerMatches
  std::vector<int> new_matches;                     // left pixels
};

// One view's matches on a scanline, laid out so that the partners of pixel p of the other view,
// at disparity indices j = 0 .. D − 1, sit at [base + step · p + j]: left pixel q + d_min + j for
// right pixel q (as they are, step +1), right pixel x − d_min − j for left pixel x (reversed,
// step −1). Partners beyond the row are kOutside (a left pixel past the right border: the match
// costs the occlusion cost) or kNoDisparity (a right pixel before the left border: the cost
// volume gives such matches the largest pixel cost).
constexpr DisparityIndex kOutside = -2;
struct PartnerMatches {
  const DisparityIndex* matches;
  int base, step;
};

PartnerMatches LayOutPartners(const DisparityIndex* matches, int width, int min_disparity,
                              int num_d, bool reversed, std::vector<DisparityIndex>& storage) {
  storage.assign(std::size_t(width + min_disparity + num_d), reversed ? kNoDisparity : kOutside);
  if (reversed) {
    std::reverse_copy(matches, matches + width, storage.begin());
    return {storage.data(), width - 1 + min_disparity, -1};
  }
  std::copy(matches, matches + width, storage.begin());
  return {storage.data(), min_disparity, 1};
}

// The disparity space as step 3 has updated it, for pixels [begin, end) of a scanline, decoded
// to floats: where cell <p, j>'s partner has a match k, the cell lies in its occlusion zone
// (j < k: the occlusion cost) or its inhibition zone (j > k: forbidden). Of a ground control
// point only the cell of its match is written, the only one the DP reads.
// (GCC 12 warns about the widening loads below with AVX-512: a false positive inside its own
// intrinsics' headers.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
void UpdatedCosts(const std::uint16_t* codes, float cost_per_code, int begin, int end, int num_d,
                  PartnerMatches partners, float occlusion_cost,
                  const DisparityIndex* ground_control, float* out) {
  const FloatV occlusion(occlusion_cost), inf(kInf), per_code(cost_per_code);
  const FloatV lane([](int i) { return float(i); });
  for (int p = begin; p < end; ++p) {
    const std::uint16_t* c = codes + std::size_t(p) * num_d;
    // Ranges are short once matches split the scanlines, too short for the hardware to see a
    // stream: ask for the costs four pixels ahead.
    for (int i = 0; i < num_d; i += 32) __builtin_prefetch(c + 4 * num_d + i);
    float* o = out + std::size_t(p - begin) * num_d;
    if (const DisparityIndex g = ground_control[p]; g != kNoDisparity) {
      o[g] = float(c[g]) * cost_per_code;
      continue;
    }
    const DisparityIndex* k = partners.matches + partners.base + partners.step * p;
    int j = 0;
    FloatV index = lane;  // j as floats, stepped rather than converted (a false dependency)
    for (; j + kLanes <= num_d; j += kLanes, index += float(kLanes)) {
      FloatV cost = FloatV(c + j, stdx::element_aligned) * per_code;
      const FloatV match(k + j, stdx::element_aligned);
      const auto matched = match >= 0.0f;
      stdx::where((matched && index < match) || match == float(kOutside), cost) = occlusion;
      stdx::where(matched && index > match, cost) = inf;
      cost.copy_to(o + j, stdx::element_aligned);
    }
    for (; j < num_d; ++j) {
      const bool matched = k[j] >= 0;
      o[j] = matched && j > k[j]                         ? kInf
             : (matched && j < k[j]) || k[j] == kOutside ? occlusion_cost
                                                         : float(c[j]) * cost_per_code;
    }
  }
}
#pragma GCC diagnostic pop

// Step 1 on one view's scanline: re-solves each range between neighbouring ground control points
// (or the ends) that holds a changed pixel; the others keep their path and R', which the DP
// would give again (ReliabilityDp::Solve). Clears `changed`. Changed ranges less than
// kMergeGap pixels apart are solved in one call, the unchanged ones between them again: the
// results are the same, and once matches have split the scanline most ranges are a few pixels
// long, too short to pay for a call each.
constexpr int kMergeGap = 16;
void SolveChangedRanges(RowWorkspace& ws, const std::uint16_t* codes, float cost_per_code,
                        int width, int num_d, PartnerMatches partners, float occlusion_cost,
                        float discontinuity_cost, const DisparityIndex* ground_control,
                        int tolerance, std::uint8_t* changed, DisparityIndex* path,
                        float* reliability) {
  int span_begin = -1, span_end = -1;  // the changed ranges [span_begin, span_end) not solved yet
  const auto solve_span = [&] {
    if (span_begin < 0) return;
    const int length = span_end - span_begin;
    ws.costs.resize(std::size_t(length) * num_d);
    UpdatedCosts(codes, cost_per_code, span_begin, span_end, num_d, partners, occlusion_cost,
                 ground_control, ws.costs.data());
    ws.dp.Solve(ws.costs.data(), length, num_d, discontinuity_cost, ground_control + span_begin,
                path + span_begin, reliability + span_begin, tolerance);
    span_begin = -1;
  };
  for (int a = 0;;) {
    int b = a + 1;  // the next ground control point, or width
    while (b < width && ground_control[b] == kNoDisparity) ++b;
    const int end = std::min(b + 1, width);
    if (std::find(changed + a, changed + end, 1) != changed + end) {
      if (span_begin < 0 || a - span_end >= kMergeGap) {
        solve_span();
        span_begin = a;
      }
      span_end = end;
    }
    if (b >= width - 1) break;
    a = b;
  }
  solve_span();
  std::fill(changed, changed + width, 0);
}

// Marks pixels [begin, end) of a scanline as changed, clipped to the row.
void MarkChanged(std::uint8_t* changed, int width, int begin, int end) {
  std::fill(changed + std::max(begin, 0), changed + std::min(end, width), 1);
}
}  // namespace

BinocularRelaxation::BinocularRelaxation(QuantizedCostVolume disparity_space, float occlusion_cost,
                                         int reliability_tolerance)
    : space_(std::move(disparity_space.codes)),
      right_space_(space_.width(), space_.height(), space_.min_disparity(),
                   space_.num_disparities()),
      cost_per_code_(disparity_space.cost_per_code),
      occlusion_cost_(occlusion_cost),
      tolerance_(reliability_tolerance),
      left_(space_.width(), space_.height(), 1, kNoDisparity),
      right_(space_.width(), space_.height(), 1, kNoDisparity),
      left_reliability_(space_.width(), space_.height(), 1, kInf),
      right_reliability_(space_.width(), space_.height(), 1, kInf),
      row_changed_(space_.height(), 1) {
  for (Suggestions* view : {&left_suggestions_, &right_suggestions_}) {
    view->path = DisparityIndexImage(space_.width(), space_.height(), 1);
    view->reliability = ImageF(space_.width(), space_.height(), 1);
    view->changed = Image<std::uint8_t>(space_.width(), space_.height(), 1, 1);
  }
  // In blocks of rows: threads writing neighbouring rows would fault in the same huge pages
  // and wait for each other's page clearing.
  const int height = space_.height(), blocks = 4 * NumThreads();
  ParallelFor(0, blocks, [&](std::int64_t b) {
    for (int y = int(b * height / blocks); y < int((b + 1) * height / blocks); ++y)
      space_.SkewedRow(y, 0, right_space_.row(y));  // beyond the row: see PartnerMatches
  });
}

std::int64_t BinocularRelaxation::Iterate(float discontinuity_cost, float reliability_threshold) {
  if (discontinuity_cost != last_discontinuity_cost_ || reliability_threshold != last_threshold_) {
    std::fill(row_changed_.begin(), row_changed_.end(), 1);
    left_suggestions_.changed.Fill(1);
    right_suggestions_.changed.Fill(1);
  }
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
  const int width = space_.width(), num_d = space_.num_disparities();
  DisparityIndexImage full(width, space_.height(), 1, kNoDisparity);
  reliability = ImageF(width, space_.height(), 1);
  ParallelFor(0, space_.height(), [&](std::int64_t y) {
    thread_local RowWorkspace ws;
    const PartnerMatches partners = LayOutPartners(
        right_.row(int(y)), width, space_.min_disparity(), num_d, true, ws.right_rev);
    ws.costs.resize(space_.row_size());
    UpdatedCosts(space_.row(int(y)), cost_per_code_, 0, width, num_d, partners, occlusion_cost_,
                 left_.row(int(y)), ws.costs.data());
    ws.dp.Solve(ws.costs.data(), width, num_d, discontinuity_cost, left_.row(int(y)),
                full.row(int(y)), reliability.row(int(y)), tolerance_);
  });
  return full;
}

int BinocularRelaxation::IterateRow(int y, float discontinuity_cost, float reliability_threshold) {
  thread_local RowWorkspace ws;
  const int width = space_.width(), num_d = space_.num_disparities();
  const int d_min = space_.min_disparity();
  DisparityIndex* left = left_.row(y);
  DisparityIndex* right = right_.row(y);

  // Step 1: suggestions in the left view, then in the right view, whose pixel q at index k is
  // left pixel q + d_k.
  DisparityIndex* left_path = left_suggestions_.path.row(y);
  DisparityIndex* right_path = right_suggestions_.path.row(y);
  float* left_rel = left_suggestions_.reliability.row(y);
  float* right_rel = right_suggestions_.reliability.row(y);
  std::uint8_t* left_changed = left_suggestions_.changed.row(y);
  std::uint8_t* right_changed = right_suggestions_.changed.row(y);
  SolveChangedRanges(ws, space_.row(y), cost_per_code_, width, num_d,
                     LayOutPartners(right, width, d_min, num_d, true, ws.right_rev),
                     occlusion_cost_, discontinuity_cost, left, tolerance_, left_changed, left_path,
                     left_rel);
  SolveChangedRanges(ws, right_space_.row(y), cost_per_code_, width, num_d,
                     LayOutPartners(left, width, d_min, num_d, false, ws.left_ext), occlusion_cost_,
                     discontinuity_cost, right, tolerance_, right_changed, right_path, right_rel);

  // Step 2: strong consistency. A new left match <x, k> is confirmed when the right pixel
  // q = x − d_k suggests the same match; confirmed pixels are ground control points already.
  ws.new_matches.clear();
  for (int x = 0; x < width; ++x) {
    if (left[x] != kNoDisparity || left_rel[x] < reliability_threshold) continue;
    const int k = left_path[x];
    const int q = x - d_min - k;
    if (q < 0 || right[q] != kNoDisparity || right_rel[q] < reliability_threshold ||
        right_path[q] != k)
      continue;
    ws.new_matches.push_back(x);
  }
  for (const int x : ws.new_matches) {
    const int k = left_path[x], q = x - d_min - k;
    left[x] = DisparityIndex(k);
    right[q] = DisparityIndex(k);
    left_reliability_.row(y)[x] = left_rel[x];
    right_reliability_.row(y)[q] = right_rel[q];
    // Step 3: the cells whose partner is q (left pixels x − k .. x − k + D − 1) or x (right
    // pixels q + k − D + 1 .. q + k) change; UpdatedCosts gives them.
    MarkChanged(left_changed, width, x - k, x - k + num_d);
    MarkChanged(right_changed, width, q + k - num_d + 1, q + k + 1);
  }
  return int(ws.new_matches.size());
}

}  // namespace rayset::stereo
