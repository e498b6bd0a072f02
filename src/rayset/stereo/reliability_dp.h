#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rayset/stereo/cost_volume.h"

namespace rayset::stereo {

// The reliability thresholding process of §5.2 on one scanline: the O(L·D) dynamic programme of
// Fig. 5-2 with a constant discontinuity cost λ, ground control points at constant cost
// (Fig. 5-5), and the simultaneous tracing of the best and the alternate paths that gives every
// match on the best path its approximate reliability R' (Fig. 5-4). Appendix A bounds the true
// reliability R of Definition 3: R' − λ ≤ R ≤ R' + λ.
//
// One object per thread: it keeps its work arrays between scanlines.
class ReliabilityDp {
 public:
  // `costs` holds `length` pixels × `num_disparities` costs, pixel p's at [p · num_disparities]
  // (+inf: forbidden). `ground_control`, if not null, gives per pixel a fixed disparity index or
  // kNoDisparity. Writes the minimum-cost path (a disparity index per pixel) and each pixel's
  // R' (+inf where no alternate path exists, e.g. at ground control points). Returns the path's
  // cost. A pixel whose costs are all +inf is crossed as if its costs were all 0 and gets
  // R' = −inf, so that no threshold keeps it; an infinite cost at a ground control point counts
  // as 0. The path and R' between two ground control points a < b depend only on the pixels
  // a .. b: solving that range alone gives them bit for bit.
  //
  // `tolerance` > 0 (an extension of Fig. 5-4) counts only alternate paths that leave the best
  // path by more than `tolerance` disparities: m'[p] is the best S[p, d] with |d − m[p]| >
  // tolerance, and the paths merge where they come within it. A match is then reliable when no
  // nearly as cheap path puts the pixel more than `tolerance` away, which is what an error
  // criterion of |d − d_true| > tolerance asks; on slanted surfaces, where the exact R' is small
  // because a step of the staircase can move by one pixel, it keeps far more matches.
  float Solve(const float* costs, int length, int num_disparities, float discontinuity_cost,
              const DisparityIndex* ground_control, DisparityIndex* path, float* reliability,
              int tolerance = 0);

  static constexpr int kMaxTolerance = 8;
  // Throws InputError unless 0 ≤ tolerance ≤ kMaxTolerance.
  static void CheckTolerance(int tolerance);

 private:
  // The forward pass: S[p, ·] for every pixel, m[p] and S[p, m[p]]; returns the cost of the
  // best path up to the last ground control point (0 without one).
  float ForwardPass(const float* costs, int length, int num_d, float lambda,
                    const DisparityIndex* ground_control);
  // Fig. 5-4's tracing of the best and the alternate path from the last pixel, after the
  // forward pass.
  void TracePaths(int length, int num_d, float lambda, const DisparityIndex* ground_control,
                  int tolerance, DisparityIndex* path, float* reliability) const;

  std::vector<float> s_;  // S[p, d] at [p · D + d]; ground control points leave theirs unused
  std::vector<std::uint8_t> gcp_jumped_;  // the best path to a ground control point jumps
  std::vector<DisparityIndex> best_;      // m[p]
  std::vector<float> best_cost_;          // S[p, m[p]]
  std::vector<float> zeros_;
  std::vector<std::uint8_t> blocked_;  // every match of the pixel is forbidden
};

// Fig. 5-4's output rule: the partial solution keeps a match of the best path where R' is at
// least `threshold`; other pixels get kNoDisparity.
void ThresholdPath(const DisparityIndex* path, const float* reliability, int length,
                   float threshold, DisparityIndex* partial);

}  // namespace rayset::stereo
