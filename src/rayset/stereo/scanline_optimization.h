#pragma once

#include <vector>

#include "rayset/stereo/cost_volume.h"

namespace rayset::stereo {

// Scharstein and Szeliski's scanline optimisation, the reference of §5.2.1: for every <p, d> the
// best predecessor is searched among all D disparities of p − 1, which costs O(L·D²) per
// scanline. The smoothness term is the same constant discontinuity cost λ as in Fig. 5-2, so both
// reach the same optimum on the same costs.
struct ScanlinePath {
  std::vector<DisparityIndex> disparity;  // per pixel
  float cost = 0;                         // Σ C[p, d_p] + λ · #{p : d_p ≠ d_{p−1}}
};

// `costs` as in ReliabilityDp::Solve (length × num_disparities, +inf forbidden).
ScanlinePath OptimizeScanline(const float* costs, int length, int num_disparities,
                              float discontinuity_cost);

// Definition 3, computed exactly for the matches <p, path[p]>, p in [first, last], of a path:
// the cost of the best path that passes through none of them minus the cost of the best path
// that passes through all of them, each found by re-running the O(L·D²) optimisation under that
// constraint. first == last gives the reliability R(p, d) of one match.
float ExactReliability(const float* costs, int length, int num_disparities,
                       float discontinuity_cost, const DisparityIndex* path, int first, int last);

}  // namespace rayset::stereo
