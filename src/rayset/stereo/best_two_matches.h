#pragma once

#include <algorithm>
#include <array>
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

// BestTwoMatches of `Pixels` pixels in one pass over the vectors load(n, d) = costs d .. d +
// kCostLanes − 1 of pixel n (+inf from num_d on), for 2 · tolerance + 1 ≤ kCostLanes: the window
// hidden around m then holds at most one disparity of each lane, and a lane's smallest outside it
// is the lane's smallest or, where that is hidden, its second smallest. Each lane keeps both
// (first occurrences first). Each pixel's search is a chain of dependent compares and blends;
// several pixels at once keep the core busy while each chain waits.
template <int Pixels, typename Load>
std::array<BestTwoMatches, Pixels> FindBestTwoMatchesInOnePass(const Load& load, int num_d,
                                                               int tolerance) {
  namespace stdx = std::experimental;
  constexpr float kInf = std::numeric_limits<float>::infinity(), kNoIndex = 1e9f;
  std::array<CostLanes, Pixels> m1, m2, i1, i2;
  for (int n = 0; n < Pixels; ++n) m1[n] = m2[n] = kInf, i1[n] = i2[n] = kNoIndex;
  CostLanes index([](int i) { return float(i); });  // exact: D ≤ 32767
  for (int d = 0; d < num_d; d += kCostLanes, index += float(kCostLanes))
    for (int n = 0; n < Pixels; ++n) {
      const CostLanes value = load(n, d);
      const auto first = value < m1[n];
      const auto second = !first && value < m2[n];
      stdx::where(second, m2[n]) = value;
      stdx::where(second, i2[n]) = index;
      stdx::where(first, m2[n]) = m1[n];
      stdx::where(first, i2[n]) = i1[n];
      stdx::where(first, m1[n]) = value;
      stdx::where(first, i1[n]) = index;
    }
  std::array<BestTwoMatches, Pixels> results;
  for (int n = 0; n < Pixels; ++n) {
    BestTwoMatches& result = results[n];
    result = {stdx::hmin(m1[n]), kInf, -1};
    if (!(result.lowest < kInf)) continue;
    CostLanes at(kNoIndex);
    stdx::where(m1[n] == result.lowest, at) = i1[n];
    result.best = int(stdx::hmin(at));
    const int hidden_begin = std::max(result.best - tolerance, 0);
    const int hidden_end = std::min(result.best + tolerance + 1, num_d);
    if (hidden_end - hidden_begin == num_d) continue;
    const auto hidden = i1[n] >= float(hidden_begin) && i1[n] < float(hidden_end);
    CostLanes outside = m1[n];
    stdx::where(hidden, outside) = m2[n];
    result.runner_up = stdx::hmin(outside);
  }
  return results;
}

}  // namespace rayset::stereo
