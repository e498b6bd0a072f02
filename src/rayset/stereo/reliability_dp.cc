#include "rayset/stereo/reliability_dp.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>
#include <experimental/simd>
#include <limits>

#include "rayset/core/error.h"
#include "rayset/stereo/best_two_matches.h"

namespace rayset::stereo {
namespace {
namespace stdx = std::experimental;
using FloatV = stdx::native_simd<float>;
constexpr int kLanes = int(FloatV::size());
constexpr float kInf = std::numeric_limits<float>::infinity();

// Fig. 5-2: at most two paths reach <p, d>: from <p − 1, d> without a discontinuity, or from the
// best path of the first p − 1 pixels at cost λ. So S[p, d] = C[p, d] + min(S[p − 1, d], via_best)
// with via_best = S[p − 1, m] + λ, m = m[p − 1]. After a ground control point (`s_prev` null) only
// m continues without a jump. Returns min_d S[p, d]. Which index is m does not matter otherwise:
// S[p − 1, m] ≤ via_best, so m continues without a jump either way.
float Relax(const float* s_prev, int m_prev, float s_m_prev, float lambda, const float* c,
            int num_d, float* s) {
  const float via_best = s_m_prev + lambda;
  const FloatV via(via_best);
  FloatV lowest(kInf);
  int d = 0;
  for (; d + kLanes <= num_d; d += kLanes) {
    const FloatV cost(c + d, stdx::element_aligned);
    const FloatV value = s_prev == nullptr
                             ? via + cost
                             : stdx::min(FloatV(s_prev + d, stdx::element_aligned), via) + cost;
    value.copy_to(s + d, stdx::element_aligned);
    lowest = stdx::min(lowest, value);
  }
  float result = stdx::hmin(lowest);
  for (; d < num_d; ++d) {
    const float previous = s_prev == nullptr ? kInf : s_prev[d];
    s[d] = std::min(previous, via_best) + c[d];
    result = std::min(result, s[d]);
  }
  if (s_prev == nullptr) {
    s[m_prev] = s_m_prev + c[m_prev];
    result = std::min(result, s[m_prev]);
  }
  return result;
}

// The index of each lane, as a float (exact: D ≤ 32767), for the branch-free searches below: a
// branch on where the minimum lies mispredicts about once a pixel, and each misprediction
// throws away the next pixel's work already under way.
const FloatV kLane([](int i) { return float(i); });
constexpr float kNoIndex = 1e9f;

// The lanes whose index lies in [begin, end).
FloatV::mask_type InRange(const FloatV& index, int begin, int end) {
  return index >= float(begin) && index < float(end);
}

// The first d outside [hidden_begin, hidden_end) with s[d] == value, or −1.
int FirstIndexOf(const float* s, int num_d, float value, int hidden_begin = 0, int hidden_end = 0) {
  const FloatV target(value);
  FloatV first(kNoIndex);
  int d = 0;
  FloatV index = kLane;  // stepped: converting d would wait on the register's last writer
  for (; d + kLanes <= num_d; d += kLanes, index += float(kLanes)) {
    const auto equal =
        FloatV(s + d, stdx::element_aligned) == target && !InRange(index, hidden_begin, hidden_end);
    stdx::where(equal, first) = stdx::min(first, index);
  }
  float result = stdx::hmin(first);
  for (; d < num_d && result == kNoIndex; ++d)
    if (s[d] == value && (d < hidden_begin || d >= hidden_end)) result = float(d);
  return result < kNoIndex ? int(result) : -1;
}

// min s[d] over d outside [hidden_begin, hidden_end); masked rather than overwritten, because
// a vector load of cells just written one by one stalls on store forwarding.
float Minimum(const float* s, int num_d, int hidden_begin = 0, int hidden_end = 0) {
  FloatV lowest(kInf);
  int d = 0;
  FloatV index = kLane;
  for (; d + kLanes <= num_d; d += kLanes, index += float(kLanes)) {
    FloatV value(s + d, stdx::element_aligned);
    stdx::where(InRange(index, hidden_begin, hidden_end), value) = kInf;
    lowest = stdx::min(lowest, value);
  }
  float result = stdx::hmin(lowest);
  for (; d < num_d; ++d)
    if (d < hidden_begin || d >= hidden_end) result = std::min(result, s[d]);
  return result;
}

// m'[p] given m[p] = best: the first index of the smallest S[p, d] with |d − best| > tolerance;
// −1 when no such d exists.
int SecondSmallest(const float* s, int num_d, int best, int tolerance) {
  const int hidden_begin = std::max(best - tolerance, 0);
  const int hidden_end = std::min(best + tolerance + 1, num_d);
  if (hidden_end - hidden_begin == num_d) return -1;
  const float runner_up = Minimum(s, num_d, hidden_begin, hidden_end);
  return runner_up < kInf ? FirstIndexOf(s, num_d, runner_up, hidden_begin, hidden_end)
                          : (hidden_begin > 0 ? 0 : hidden_end);
}

// BestTwoMatches of a pixel's costs in any case (FindBestTwoMatchesInOnePass needs a small
// tolerance).
BestTwoMatches FindBestTwoMatches(const float* c, int num_d, int tolerance) {
  if (2 * tolerance + 1 <= kLanes) {
    return FindBestTwoMatchesInOnePass<1>(
        [&](int, int d) {
          if (d + kLanes <= num_d) return FloatV(c + d, stdx::element_aligned);
          std::array<float, kLanes> tail;
          tail.fill(kInf);
          std::copy(c + d, c + num_d, tail.begin());
          return FloatV(tail.data(), stdx::element_aligned);
        },
        num_d, tolerance)[0];
  }
  BestTwoMatches result{Minimum(c, num_d), kInf, -1};
  if (!(result.lowest < kInf)) return result;
  result.best = FirstIndexOf(c, num_d, result.lowest);
  const int second = SecondSmallest(c, num_d, result.best, tolerance);
  if (second >= 0) result.runner_up = c[second];
  return result;
}

// λ = 0: a jump costs nothing, so the best path is every pixel's cheapest match and the
// alternate path merges with it at every pixel, which makes R' the margin of the best match more
// than `tolerance` away (Fig. 5-4 with one-pixel segments). No pixel waits for the one before,
// and the margin is exact rather than a difference of two running sums.
float SolveWithoutDiscontinuityCost(const float* costs, int length, int num_d,
                                    const DisparityIndex* ground_control, DisparityIndex* path,
                                    float* reliability, int tolerance) {
  float total = 0;
  for (int p = 0; p < length; ++p) {
    const float* c = costs + std::size_t(p) * num_d;
    const DisparityIndex g = ground_control != nullptr ? ground_control[p] : kNoDisparity;
    if (g != kNoDisparity) {
      path[p] = g;
      reliability[p] = kInf;
      total += c[g] < kInf ? c[g] : 0.0f;
      continue;
    }
    const BestTwoMatches two = FindBestTwoMatches(c, num_d, tolerance);
    path[p] = DisparityIndex(std::max(two.best, 0));
    reliability[p] = two.margin();
    total += two.best >= 0 ? two.lowest : 0.0f;
  }
  return total;
}
bool IsGroundControl(const DisparityIndex* ground_control, int p) {
  return ground_control != nullptr && ground_control[p] != kNoDisparity;
}

}  // namespace

void ReliabilityDp::CheckTolerance(int tolerance) {
  CheckInput(tolerance >= 0 && tolerance <= kMaxTolerance,
             "reliability tolerance {} must lie in [0, {}]", tolerance, kMaxTolerance);
}

float ReliabilityDp::Solve(const float* costs, int length, int num_disparities,
                           float discontinuity_cost, const DisparityIndex* ground_control,
                           DisparityIndex* path, float* reliability, int tolerance) {
  CheckTolerance(tolerance);
  CheckInput(discontinuity_cost >= 0, "discontinuity cost {} must be >= 0", discontinuity_cost);
  if (discontinuity_cost == 0)
    return SolveWithoutDiscontinuityCost(costs, length, num_disparities, ground_control, path,
                                         reliability, tolerance);
  s_.resize(std::max(s_.size(), std::size_t(length) * num_disparities));
  best_.resize(length);
  best_cost_.resize(length);
  gcp_jumped_.assign(length, 0);
  blocked_.assign(length, 0);
  const float total =
      ForwardPass(costs, length, num_disparities, discontinuity_cost, ground_control);
  TracePaths(length, num_disparities, discontinuity_cost, ground_control, tolerance, path,
             reliability);
  return total + best_cost_[length - 1];
}

float ReliabilityDp::ForwardPass(const float* costs, int length, int num_d, float lambda,
                                 const DisparityIndex* ground_control) {
  const auto is_gcp = [ground_control](int p) { return IsGroundControl(ground_control, p); };
  const auto row = [&](int p) { return s_.data() + std::size_t(p) * num_d; };
  float total = 0;
  // Each pixel waits for min_d S[p − 1, d] only; finding m[p] lies off that chain. A ground
  // control point has only S[p, g], in best_cost_.
  for (int p = 0; p < length; ++p) {
    const float* c = costs + std::size_t(p) * num_d;
    const bool prev_is_gcp = p > 0 && is_gcp(p - 1);
    const int m_prev = prev_is_gcp ? ground_control[p - 1] : 0;
    const float s_m_prev = p > 0 ? best_cost_[p - 1] : 0.0f;
    if (is_gcp(p)) {
      // Fig. 5-5: a ground control point costs O(1).
      const DisparityIndex g = ground_control[p];
      const float c_g = c[g] < kInf ? c[g] : 0.0f;
      float s_g = c_g;
      if (p > 0) {
        const float s_prev_g = prev_is_gcp ? (g == m_prev ? s_m_prev : kInf) : row(p - 1)[g];
        const bool jump = s_m_prev + lambda < s_prev_g;
        gcp_jumped_[p] = jump;
        s_g = (jump ? s_m_prev + lambda : s_prev_g) + c_g;
      }
      // Every path passes <p, g>: what follows is the same problem whatever S[p, g] is, so it
      // restarts from 0. A range between two ground control points is then solved exactly
      // alike within the scanline and on its own (ScanlineRelaxation re-solves only those).
      total += s_g;
      best_[p] = g;
      best_cost_[p] = 0;
      continue;
    }
    float* s = row(p);
    // No row before the first pixel (forming its address would be undefined behaviour).
    const float* s_prev = prev_is_gcp || p == 0 ? nullptr : row(p - 1);
    const auto relax = [&](const float* pixel_costs) {
      if (p == 0) {
        std::copy(pixel_costs, pixel_costs + num_d, s);
        return Minimum(s, num_d);
      }
      return Relax(s_prev, m_prev, s_m_prev, lambda, pixel_costs, num_d, s);
    };
    float lowest = relax(c);
    if (!(lowest < kInf)) {
      // Every match of p is forbidden: cross p at zero cost; it is never output.
      blocked_[p] = 1;
      zeros_.assign(num_d, 0.0f);
      lowest = relax(zeros_.data());
    }
    best_cost_[p] = lowest;  // = S[p, m[p]]
    best_[p] = DisparityIndex(FirstIndexOf(s, num_d, lowest));
  }
  return total;
}

void ReliabilityDp::TracePaths(int length, int num_d, float lambda,
                               const DisparityIndex* ground_control, int tolerance,
                               DisparityIndex* path, float* reliability) const {
  const auto is_gcp = [ground_control](int p) { return IsGroundControl(ground_control, p); };
  const auto row = [&](int p) { return s_.data() + std::size_t(p) * num_d; };
  // T[p, d], the disparity at p − 1 of the best path to <p, d>: m[p − 1] where that path jumps.
  // After a ground control point every path comes from it.
  const auto previous = [&](int p, int d) {
    const int m_prev = best_[p - 1];
    if (is_gcp(p)) return gcp_jumped_[p] ? m_prev : d;
    if (is_gcp(p - 1)) return m_prev;
    return row(p - 1)[d] < best_cost_[p - 1] + lambda ? d : m_prev;
  };

  // Where the paths merge (always at m[p]; with a tolerance, where they come within it), a new
  // alternate path starts at m'[p], and R' of the segment is S[p, m'[p]] − S[p, m[p]].
  const auto merged = [tolerance](int a, int b) { return std::abs(a - b) <= tolerance; };
  int best_id = best_[length - 1], second_id = best_id;
  float r = kInf;
  for (int p = length - 1; p >= 0; --p) {
    if (merged(best_id, second_id)) {
      // m'[p] matters only where an alternate path starts, so it is found here, not at every p.
      second_id = is_gcp(p) ? -1 : SecondSmallest(row(p), num_d, best_[p], tolerance);
      r = second_id >= 0 ? row(p)[second_id] - best_cost_[p] : kInf;
      if (second_id < 0) second_id = best_id;
    }
    path[p] = DisparityIndex(best_id);
    reliability[p] = blocked_[p] ? -kInf : r;
    if (p == 0) break;
    const bool alternate_pending = !merged(second_id, best_id);
    best_id = previous(p, best_id);
    second_id = alternate_pending ? previous(p, second_id) : best_id;
  }
}

void ThresholdPath(const DisparityIndex* path, const float* reliability, int length,
                   float threshold, DisparityIndex* partial) {
  for (int p = 0; p < length; ++p)
    partial[p] = reliability[p] >= threshold ? path[p] : kNoDisparity;
}

}  // namespace rayset::stereo
