#pragma once

#include <algorithm>
#include <experimental/simd>
#include <limits>

namespace rayset::stereo {

// Vectors of a pixel's costs, as the one-pass search below reads them.
using CostLanes = std::experimental::native_simd<float>;
inline constexpr int kCostLanes = int(CostLanes::size());

// A pixel's best match and its margin, the reliability of §5.2 at λ = 0: the smallest cost and
// its first index m, and the smallest cost of the matches more than `tolerance` disparities
// from m (+inf where there is none or every match is forbidden; best −1 where every match is).
struct BestTwoMatches {
  float lowest, runner_up;
  int best;

  // R' of the best match (Fig. 5-4 with one-pixel segments): −inf where every match is
  // forbidden, so that no threshold keeps it.
  float margin() const {
    return best >= 0 ? runner_up - lowest : -std::numeric_limits<float>::infinity();
  }
};

// BestTwoMatches in one pass over the vectors load(d) = costs d .. d + kCostLanes − 1 (+inf
// from num_d on), for 2 · tolerance + 1 ≤ kCostLanes: the window hidden around m then holds at
// most one disparity of each lane, and a lane's smallest outside it is the lane's smallest or,
// where that is hidden, its second smallest. Each lane keeps both (first occurrences first).
template <typename Load>
BestTwoMatches FindBestTwoMatchesInOnePass(const Load& load, int num_d, int tolerance) {
  namespace stdx = std::experimental;
  constexpr float kInf = std::numeric_limits<float>::infinity(), kNoIndex = 1e9f;
  CostLanes m1(kInf), m2(kInf), i1(kNoIndex), i2(kNoIndex);
  CostLanes index([](int i) { return float(i); });  // exact: D ≤ 32767
  for (int d = 0; d < num_d; d += kCostLanes, index += float(kCostLanes)) {
    const CostLanes value = load(d);
    const auto first = value < m1;
    const auto second = !first && value < m2;
    stdx::where(second, m2) = value;
    stdx::where(second, i2) = index;
    stdx::where(first, m2) = m1;
    stdx::where(first, i2) = i1;
    stdx::where(first, m1) = value;
    stdx::where(first, i1) = index;
  }
  BestTwoMatches result{stdx::hmin(m1), kInf, -1};
  if (!(result.lowest < kInf)) return result;
  CostLanes at(kNoIndex);
  stdx::where(m1 == result.lowest, at) = i1;
  result.best = int(stdx::hmin(at));
  const int hidden_begin = std::max(result.best - tolerance, 0);
  const int hidden_end = std::min(result.best + tolerance + 1, num_d);
  if (hidden_end - hidden_begin == num_d) return result;
  const auto hidden = i1 >= float(hidden_begin) && i1 < float(hidden_end);
  CostLanes outside = m1;
  stdx::where(hidden, outside) = m2;
  result.runner_up = stdx::hmin(outside);
  return result;
}

}  // namespace rayset::stereo
