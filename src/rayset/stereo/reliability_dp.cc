#include "rayset/stereo/reliability_dp.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace rayset::stereo {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

// Fig. 5-2: at most two paths reach <p, d>: from <p − 1, d> without a discontinuity, or from the
// best path of the first p − 1 pixels at cost λ.
void Relax(bool first, bool prev_is_gcp, const float* s_prev, int m_prev, float s_m_prev,
           float lambda, const float* c, int num_d, float* s, std::uint8_t* jumped) {
  if (first) {
    std::copy(c, c + num_d, s);
  } else if (prev_is_gcp) {
    for (int d = 0; d < num_d; ++d) {
      const bool jump = d != m_prev;
      jumped[d] = jump;
      s[d] = s_m_prev + (jump ? lambda : 0.0f) + c[d];
    }
  } else {
    const float via_best = s_m_prev + lambda;
    for (int d = 0; d < num_d; ++d) {
      const bool stay = d == m_prev || s_prev[d] < via_best;
      jumped[d] = !stay;
      s[d] = (stay ? s_prev[d] : via_best) + c[d];
    }
  }
}

// m[p] and m'[p]: the smallest and the second-smallest S[p, ·], the first index on ties;
// second = -1 when there is one disparity only.
void FindTwoSmallest(const float* s, int num_d, int& best, int& second) {
  float b1 = s[0], b2 = kInf;
  best = 0;
  second = -1;
  for (int d = 1; d < num_d; ++d) {
    const float v = s[d];
    if (v < b1) {
      b2 = b1;
      second = best;
      b1 = v;
      best = d;
    } else if (second < 0 || v < b2) {
      b2 = v;
      second = d;
    }
  }
}
}  // namespace

float ReliabilityDp::Solve(const float* costs, int length, int num_disparities,
                           float discontinuity_cost, const DisparityIndex* ground_control,
                           DisparityIndex* path, float* reliability) {
  const int num_d = num_disparities;
  const float lambda = discontinuity_cost;
  s_prev_.resize(num_d);
  s_cur_.resize(num_d);
  jumped_.resize(std::size_t(length) * num_d);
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
    std::uint8_t* jumped = jumped_.data() + std::size_t(p) * num_d;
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
    Relax(p == 0, prev_is_gcp, s_prev_.data(), m_prev, s_m_prev, lambda, c, num_d, s, jumped);
    int i1, i2;
    FindTwoSmallest(s, num_d, i1, i2);
    if (!(s[i1] < kInf)) {
      // Every match of p is forbidden: cross p at zero cost; it is never output.
      blocked_[p] = 1;
      zeros_.assign(num_d, 0.0f);
      Relax(p == 0, prev_is_gcp, s_prev_.data(), m_prev, s_m_prev, lambda, zeros_.data(), num_d, s,
            jumped);
      FindTwoSmallest(s, num_d, i1, i2);
    }
    best_[p] = DisparityIndex(i1);
    best_cost_[p] = s[i1];
    second_[p] = DisparityIndex(i2);
    second_cost_[p] = i2 >= 0 ? s[i2] : kInf;
    std::swap(s_prev_, s_cur_);
    prev_is_gcp = false;
  }

  // Fig. 5-4: trace the best path and the alternate path together from the last pixel; where
  // they merge (always at m[p]), a new alternate path starts at m'[p], and R' of the segment is
  // S[p, m'[p]] − S[p, m[p]].
  const float total = best_cost_[length - 1];
  int best_id = best_[length - 1], second_id = best_id;
  float r = kInf;
  for (int p = length - 1; p >= 0; --p) {
    if (best_id == second_id) {
      second_id = second_[p];
      r = second_id >= 0 ? second_cost_[p] - best_cost_[p] : kInf;
      if (second_id < 0) second_id = best_id;
    }
    path[p] = DisparityIndex(best_id);
    reliability[p] = blocked_[p] ? -kInf : r;
    if (p == 0) break;
    const std::uint8_t* jumped = jumped_.data() + std::size_t(p) * num_d;
    const int m_prev = best_[p - 1];
    const bool alternate_pending = second_id != best_id;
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
