#include "rayset/stereo/scanline_optimization.h"

#include <cstddef>
#include <limits>

#include "rayset/core/error.h"

namespace rayset::stereo {

ScanlinePath OptimizeScanline(const float* costs, int length, int num_disparities,
                              float discontinuity_cost) {
  CheckInput(length > 0 && num_disparities > 0, "scanline of {} pixels x {} disparities is empty",
             length, num_disparities);
  const int num_d = num_disparities;
  std::vector<float> s_prev(costs, costs + num_d), s_cur(num_d);
  std::vector<DisparityIndex> from(std::size_t(length) * num_d, 0);
  for (int p = 1; p < length; ++p) {
    const float* c = costs + std::size_t(p) * num_d;
    DisparityIndex* f = from.data() + std::size_t(p) * num_d;
    for (int d = 0; d < num_d; ++d) {
      // All D predecessors, each with its own transition cost.
      float best = std::numeric_limits<float>::infinity();
      int arg = d;
      for (int e = 0; e < num_d; ++e) {
        const float v = s_prev[e] + (e == d ? 0.0f : discontinuity_cost);
        if (v < best) {
          best = v;
          arg = e;
        }
      }
      s_cur[d] = best + c[d];
      f[d] = DisparityIndex(arg);
    }
    s_prev.swap(s_cur);
  }
  ScanlinePath path;
  path.disparity.resize(length);
  int d = 0;
  for (int e = 1; e < num_d; ++e)
    if (s_prev[e] < s_prev[d]) d = e;
  path.cost = s_prev[d];
  for (int p = length - 1; p >= 0; --p) {
    path.disparity[p] = DisparityIndex(d);
    d = from[std::size_t(p) * num_d + d];
  }
  return path;
}

float ExactReliability(const float* costs, int length, int num_disparities,
                       float discontinuity_cost, const DisparityIndex* path, int first, int last) {
  CheckInput(first >= 0 && first <= last && last < length,
             "pixels [{}, {}] lie outside a scanline of {} pixels", first, last, length);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const std::size_t num_d = std::size_t(num_disparities);
  std::vector<float> constrained(costs, costs + std::size_t(length) * num_d);
  // Passing through all of them: every other match of those pixels forbidden.
  for (int p = first; p <= last; ++p)
    for (std::size_t e = 0; e < num_d; ++e)
      if (int(e) != path[p]) constrained[p * num_d + e] = kInf;
  const float passing =
      OptimizeScanline(constrained.data(), length, num_disparities, discontinuity_cost).cost;
  // Passing through none of them.
  for (int p = first; p <= last; ++p)
    for (std::size_t e = 0; e < num_d; ++e)
      constrained[p * num_d + e] = int(e) == path[p] ? kInf : costs[p * num_d + e];
  const float avoiding =
      OptimizeScanline(constrained.data(), length, num_disparities, discontinuity_cost).cost;
  return avoiding - passing;
}

}  // namespace rayset::stereo
