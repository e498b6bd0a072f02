#include "rayset/stereo/reliability_dp.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <experimental/simd>
#include <limits>

#include "rayset/core/error.h"

namespace rayset::stereo {
namespace {
namespace stdx = std::experimental;
using FloatV = stdx::native_simd<float>;
constexpr int kLanes = int(FloatV::size());
constexpr float kInf = std::numeric_limits<float>::infinity();

// Fig. 5-2: at most two paths reach <p, d>: from <p − 1, d> without a discontinuity, or from the
// best path of the first p − 1 pixels at cost λ. So S[p, d] = C[p, d] + min(S[p − 1, d], via_best)
// with via_best = S[p − 1, m] + λ, m = m[p − 1]. After a ground control point (`s_prev` null) only
// m continues without a jump. Returns min_d S[p, d].
float Relax(const float* s_prev, int m_prev, float s_m_prev, float lambda, const float* c,
            int num_d, float* s, bool* jumped) {
  const float via_best = s_m_prev + lambda;
  const FloatV via(via_best);
  FloatV lowest(kInf);
  // (A mask broadcast from `true` and stored with copy_to fills only 4 lanes under GCC 12 with
  // AVX-512, so the all-jump case is a plain fill.)
  if (s_prev == nullptr) std::fill(jumped, jumped + num_d, true);
  int d = 0;
  for (; d + kLanes <= num_d; d += kLanes) {
    const FloatV cost(c + d, stdx::element_aligned);
    FloatV value;
    if (s_prev == nullptr) {
      value = via + cost;
    } else {
      const FloatV previous(s_prev + d, stdx::element_aligned);
      value = stdx::min(previous, via) + cost;
      (!(previous < via)).copy_to(jumped + d, stdx::element_aligned);
    }
    value.copy_to(s + d, stdx::element_aligned);
    lowest = stdx::min(lowest, value);
  }
  float result = stdx::hmin(lowest);
  for (; d < num_d; ++d) {
    const float previous = s_prev == nullptr ? kInf : s_prev[d];
    jumped[d] = !(previous < via_best);
    s[d] = std::min(previous, via_best) + c[d];
    result = std::min(result, s[d]);
  }
  // m itself never jumps: S[p − 1, m] ≤ via_best.
  jumped[m_prev] = false;
  if (s_prev == nullptr) {
    s[m_prev] = s_m_prev + c[m_prev];
    result = std::min(result, s[m_prev]);
  }
  return result;
}

// The first d with s[d] == value, or −1.
int FirstIndexOf(const float* s, int num_d, float value) {
  const FloatV target(value);
  int d = 0;
  for (; d + kLanes <= num_d; d += kLanes) {
    const auto equal = FloatV(s + d, stdx::element_aligned) == target;
    if (stdx::any_of(equal)) return d + stdx::find_first_set(equal);
  }
  for (; d < num_d; ++d)
    if (s[d] == value) return d;
  return -1;
}

float Minimum(const float* s, int num_d) {
  FloatV lowest(kInf);
  int d = 0;
  for (; d + kLanes <= num_d; d += kLanes)
    lowest = stdx::min(lowest, FloatV(s + d, stdx::element_aligned));
  float result = stdx::hmin(lowest);
  for (; d < num_d; ++d) result = std::min(result, s[d]);
  return result;
}

// m[p] and m'[p]: the first index of the smallest S[p, ·], and the first index of the smallest
// S[p, d] with |d − m[p]| > tolerance; second = −1 when no such d exists.
void FindTwoSmallest(float* s, int num_d, float lowest, int tolerance, int& best, int& second) {
  best = FirstIndexOf(s, num_d, lowest);
  const int hidden_begin = std::max(best - tolerance, 0);
  const int hidden_end = std::min(best + tolerance + 1, num_d);
  second = -1;
  if (hidden_end - hidden_begin == num_d) return;
  float saved[2 * ReliabilityDp::kMaxTolerance + 1];
  std::copy(s + hidden_begin, s + hidden_end, saved);
  std::fill(s + hidden_begin, s + hidden_end, kInf);
  const float runner_up = Minimum(s, num_d);
  second =
      runner_up < kInf ? FirstIndexOf(s, num_d, runner_up) : (hidden_begin > 0 ? 0 : hidden_end);
  std::copy(saved, saved + (hidden_end - hidden_begin), s + hidden_begin);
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
  const int num_d = num_disparities;
  const float lambda = discontinuity_cost;
  s_prev_.resize(num_d);
  s_cur_.resize(num_d);
  const std::size_t cells = std::size_t(length) * num_d;
  if (jumped_capacity_ < cells) {
    jumped_ = std::make_unique<bool[]>(cells);
    jumped_capacity_ = cells;
  }
  best_.resize(length);
  second_.resize(length);
  best_cost_.resize(length);
  second_cost_.resize(length);
  blocked_.assign(length, 0);

  // The previous pixel is either a ground control point, whose only finite entry is
  // S[p − 1, g], or a full row in s_prev_.
  bool prev_is_gcp = false;
  for (int p = 0; p < length; ++p) {
    const float* c = costs + std::size_t(p) * num_d;
    bool* jumped = jumped_.get() + std::size_t(p) * num_d;
    const DisparityIndex g = ground_control != nullptr ? ground_control[p] : kNoDisparity;
    const DisparityIndex m_prev = p > 0 ? best_[p - 1] : 0;
    const float s_m_prev = p > 0 ? best_cost_[p - 1] : 0.0f;

    if (g != kNoDisparity) {
      // Fig. 5-5: a ground control point costs O(1).
      const float c_g = c[g] < kInf ? c[g] : 0.0f;
      float s_g;
      if (p == 0) {
        s_g = c_g;
      } else {
        const float s_prev_g = prev_is_gcp ? (g == m_prev ? s_m_prev : kInf) : s_prev_[g];
        const bool jump = m_prev != g && s_m_prev + lambda < s_prev_g;
        jumped[g] = jump;
        s_g = (jump ? s_m_prev + lambda : s_prev_g) + c_g;
      }
      best_[p] = g;
      best_cost_[p] = s_g;
      second_[p] = kNoDisparity;
      second_cost_[p] = kInf;
      prev_is_gcp = true;
      continue;
    }

    float* s = s_cur_.data();
    const float* s_prev = prev_is_gcp ? nullptr : s_prev_.data();
    const auto relax = [&](const float* pixel_costs) {
      if (p == 0) {
        std::copy(pixel_costs, pixel_costs + num_d, s);
        return Minimum(s, num_d);
      }
      return Relax(s_prev, m_prev, s_m_prev, lambda, pixel_costs, num_d, s, jumped);
    };
    float lowest = relax(c);
    if (!(lowest < kInf)) {
      // Every match of p is forbidden: cross p at zero cost; it is never output.
      blocked_[p] = 1;
      zeros_.assign(num_d, 0.0f);
      lowest = relax(zeros_.data());
    }
    int i1, i2;
    FindTwoSmallest(s, num_d, lowest, tolerance, i1, i2);
    best_[p] = DisparityIndex(i1);
    best_cost_[p] = s[i1];
    second_[p] = DisparityIndex(i2);
    second_cost_[p] = i2 >= 0 ? s[i2] : kInf;
    std::swap(s_prev_, s_cur_);
    prev_is_gcp = false;
  }

  // Fig. 5-4: trace the best path and the alternate path together from the last pixel; where
  // they merge (always at m[p]; with a tolerance, where they come within it), a new alternate
  // path starts at m'[p], and R' of the segment is S[p, m'[p]] − S[p, m[p]].
  const auto merged = [tolerance](int a, int b) { return std::abs(a - b) <= tolerance; };
  const float total = best_cost_[length - 1];
  int best_id = best_[length - 1], second_id = best_id;
  float r = kInf;
  for (int p = length - 1; p >= 0; --p) {
    if (merged(best_id, second_id)) {
      second_id = second_[p];
      r = second_id >= 0 ? second_cost_[p] - best_cost_[p] : kInf;
      if (second_id < 0) second_id = best_id;
    }
    path[p] = DisparityIndex(best_id);
    reliability[p] = blocked_[p] ? -kInf : r;
    if (p == 0) break;
    const bool* jumped = jumped_.get() + std::size_t(p) * num_d;
    const int m_prev = best_[p - 1];
    const bool alternate_pending = !merged(second_id, best_id);
    best_id = jumped[best_id] ? m_prev : best_id;
    second_id = alternate_pending ? (jumped[second_id] ? m_prev : second_id) : best_id;
  }
  return total;
}

void ThresholdPath(const DisparityIndex* path, const float* reliability, int length,
                   float threshold, DisparityIndex* partial) {
  for (int p = 0; p < length; ++p)
    partial[p] = reliability[p] >= threshold ? path[p] : kNoDisparity;
}

}  // namespace rayset::stereo
