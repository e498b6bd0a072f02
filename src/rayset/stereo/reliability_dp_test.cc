#include "rayset/stereo/reliability_dp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/stereo/scanline_optimization.h"

namespace rayset::stereo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::vector<float> RandomCosts(int length, int num_d, std::mt19937& rng, float scale = 10.0f) {
  std::uniform_real_distribution<float> uniform(0.0f, scale);
  std::vector<float> costs(std::size_t(length) * num_d);
  for (float& c : costs) c = uniform(rng);
  return costs;
}

// Σ C[p, d_p] + λ · (number of discontinuities), computed independently of both optimisers.
double PathCost(const std::vector<float>& costs, int num_d, const std::vector<DisparityIndex>& path,
                float lambda) {
  double total = 0;
  for (std::size_t p = 0; p < path.size(); ++p) {
    total += costs[p * num_d + path[p]];
    if (p > 0 && path[p] != path[p - 1]) total += lambda;
  }
  return total;
}

struct DpResult {
  std::vector<DisparityIndex> path;
  std::vector<float> reliability;
  float cost;
};

DpResult RunDp(const std::vector<float>& costs, int length, int num_d, float lambda,
               const std::vector<DisparityIndex>* gcp = nullptr, int tolerance = 0) {
  ReliabilityDp dp;
  DpResult result{std::vector<DisparityIndex>(length), std::vector<float>(length), 0};
  result.cost = dp.Solve(costs.data(), length, num_d, lambda, gcp ? gcp->data() : nullptr,
                         result.path.data(), result.reliability.data(), tolerance);
  return result;
}

TEST(ReliabilityDpTest, ReachesTheSameOptimumAsScanlineOptimization) {
  std::mt19937 rng(1);
  for (const float lambda : {0.0f, 0.5f, 2.0f, 8.0f, 40.0f}) {
    for (int trial = 0; trial < 20; ++trial) {
      const int length = 5 + trial * 3, num_d = 2 + trial % 9;
      const std::vector<float> costs = RandomCosts(length, num_d, rng);
      const DpResult dp = RunDp(costs, length, num_d, lambda);
      const ScanlinePath reference = OptimizeScanline(costs.data(), length, num_d, lambda);
      EXPECT_NEAR(dp.cost, reference.cost, 1e-3) << "lambda " << lambda << " trial " << trial;
      EXPECT_NEAR(PathCost(costs, num_d, dp.path, lambda), reference.cost, 1e-3);
      // Random real costs have a unique optimum, so the paths agree too.
      EXPECT_EQ(dp.path, reference.disparity) << "lambda " << lambda << " trial " << trial;
    }
  }
}

// Appendix A on random cost volumes, against exact reliabilities found by re-running the
// optimisation under the "do not pass" constraint. R' belongs to a segment of the best path (from
// one merge of the best and the alternate path to the next); the proof bounds the reliability of
// the segment as a whole: R' − λ ≤ R_segment ≤ R' + λ. For one match, which a path can avoid more
// cheaply than the whole segment, only the upper bound R ≤ R' + λ follows (see the next test).
TEST(ReliabilityDpTest, AppendixABoundsHoldOnRandomCostVolumes) {
  std::mt19937 rng(7);
  int segments = 0, inexact = 0;
  for (const float lambda : {0.0f, 1.0f, 3.0f, 10.0f}) {
    for (int trial = 0; trial < 12; ++trial) {
      const int length = 6 + trial * 2, num_d = 3 + trial % 6;
      const std::vector<float> costs = RandomCosts(length, num_d, rng);
      const DpResult dp = RunDp(costs, length, num_d, lambda);
      for (int p = 0; p < length; ++p) {
        const float single =
            ExactReliability(costs.data(), length, num_d, lambda, dp.path.data(), p, p);
        EXPECT_GE(single, 0.0f);
        EXPECT_LE(single, dp.reliability[p] + lambda + 1e-3f) << "p " << p << " λ " << lambda;
      }
      // Segments are the runs of equal R' (random real costs make neighbours' R' differ).
      for (int first = 0; first < length;) {
        int last = first;
        while (last + 1 < length && dp.reliability[last + 1] == dp.reliability[first]) ++last;
        const float approx = dp.reliability[first];
        const float exact =
            ExactReliability(costs.data(), length, num_d, lambda, dp.path.data(), first, last);
        EXPECT_LE(approx - lambda, exact + 1e-3f) << "[" << first << ", " << last << "]";
        EXPECT_LE(exact, approx + lambda + 1e-3f) << "[" << first << ", " << last << "]";
        ++segments;
        inexact += std::abs(exact - approx) > 1e-3f;
        first = last + 1;
      }
    }
  }
  EXPECT_GT(segments, 200);
  // With λ > 0 the approximation is not exact everywhere, so the bounds are not met trivially.
  EXPECT_GT(inexact, 0);
}

// The lower bound does not hold for a single match: costs (pixel 0: 4, 5; pixel 1: 0, 7) and
// λ = 3. The best path is (0, 0) at cost 4, one segment with R' = S[1, 1] − S[1, 0] = 12 − 4 = 8,
// but the path (1, 0) avoids <0, 0> at cost 5 + 3 + 0 = 8, so R(0, 0) = 4 < R' − λ = 5.
TEST(ReliabilityDpTest, SingleMatchReliabilityCanBeBelowTheSegmentBound) {
  const std::vector<float> costs = {4, 5, 0, 7};
  const DpResult dp = RunDp(costs, 2, 2, 3.0f);
  EXPECT_EQ(dp.path, (std::vector<DisparityIndex>{0, 0}));
  EXPECT_FLOAT_EQ(dp.reliability[0], 8.0f);
  EXPECT_FLOAT_EQ(ExactReliability(costs.data(), 2, 2, 3.0f, dp.path.data(), 0, 0), 4.0f);
  EXPECT_FLOAT_EQ(ExactReliability(costs.data(), 2, 2, 3.0f, dp.path.data(), 0, 1), 8.0f);
}

TEST(ReliabilityDpTest, WithoutDiscontinuityCostReliabilityIsTheCostMargin) {
  std::mt19937 rng(3);
  const int length = 40, num_d = 7;
  const std::vector<float> costs = RandomCosts(length, num_d, rng);
  const DpResult dp = RunDp(costs, length, num_d, 0.0f);
  for (int p = 0; p < length; ++p) {
    std::vector<float> c(costs.begin() + p * num_d, costs.begin() + (p + 1) * num_d);
    std::vector<float> sorted = c;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(c[dp.path[p]], sorted[0]);
    EXPECT_EQ(dp.reliability[p], sorted[1] - sorted[0]);
  }
}

// With λ = 0 every pixel is a segment of its own, so R' with a tolerance t is the margin of the
// best cost more than t disparities away; the path does not depend on t.
TEST(ReliabilityDpTest, ToleranceCountsOnlyAlternativesFartherThanIt) {
  std::mt19937 rng(4);
  // Whole-numbered costs make ties, which must go to the first index; some are forbidden. Both a
  // range narrower than a vector and a wide one, and every tolerance up to the largest.
  for (const int num_d : {9, 40}) {
    const int length = 60;
    std::vector<float> costs(std::size_t(length) * num_d);
    for (float& c : costs) c = rng() % 13 == 0 ? kInf : float(rng() % 6);
    const DpResult exact = RunDp(costs, length, num_d, 0.0f);
    for (const int tolerance : {0, 1, 2, 4, 7, 8}) {
      const DpResult dp = RunDp(costs, length, num_d, 0.0f, nullptr, tolerance);
      EXPECT_EQ(dp.path, exact.path);
      for (int p = 0; p < length; ++p) {
        const float* c = costs.data() + p * num_d;
        const int first_min = int(std::min_element(c, c + num_d) - c);
        if (!(c[first_min] < kInf)) {
          EXPECT_EQ(dp.reliability[p], -kInf);
          continue;
        }
        EXPECT_EQ(dp.path[p], first_min) << "num_d " << num_d << " p " << p;
        float margin = kInf;
        for (int d = 0; d < num_d; ++d)
          if (std::abs(d - first_min) > tolerance) margin = std::min(margin, c[d] - c[first_min]);
        EXPECT_EQ(dp.reliability[p], margin)
            << "num_d " << num_d << " tolerance " << tolerance << " p " << p;
      }
    }
  }
  const std::vector<float> costs = RandomCosts(40, 9, rng);
  EXPECT_THROW(RunDp(costs, 40, 9, 0.0f, nullptr, -1), InputError);
  EXPECT_THROW(RunDp(costs, 40, 9, 0.0f, nullptr, ReliabilityDp::kMaxTolerance + 1), InputError);
  EXPECT_THROW(RunDp(costs, 40, 9, -1.0f), InputError);
  // No disparity lies farther than the tolerance: nothing contests the path.
  const DpResult narrow = RunDp(RandomCosts(10, 3, rng), 10, 3, 1.0f, nullptr, 2);
  for (const float r : narrow.reliability) EXPECT_EQ(r, kInf);
}

// A slanted surface seen by the DP: the true disparity rises by one every 4 pixels and costs
// grow by 0.5 per disparity of distance to it. The best path is a staircase of steps of 2 that
// stays within 1 of the truth; exact R' is 0 on most of it (an equally cheap path moves each
// step), while with a tolerance of 1 the whole staircase has R' >= λ.
TEST(ReliabilityDpTest, ToleranceOneKeepsASlantedSurface) {
  const int length = 48, num_d = 16;
  std::vector<float> costs(std::size_t(length) * num_d);
  for (int p = 0; p < length; ++p)
    for (int d = 0; d < num_d; ++d) costs[p * num_d + d] = 0.5f * float(std::abs(d - (2 + p / 4)));
  const DpResult exact = RunDp(costs, length, num_d, 2.0f);
  const DpResult tolerant = RunDp(costs, length, num_d, 2.0f, nullptr, 1);
  int exact_reliable = 0, tolerant_reliable = 0;
  for (int p = 0; p < length; ++p) {
    EXPECT_LE(std::abs(tolerant.path[p] - (2 + p / 4)), 1) << p;
    exact_reliable += exact.reliability[p] >= 2;
    tolerant_reliable += tolerant.reliability[p] >= 2;
  }
  EXPECT_EQ(tolerant_reliable, length);
  EXPECT_LT(exact_reliable, length / 2);
}

TEST(ReliabilityDpTest, GroundControlPointsFixThePathAndMatchTheConstrainedOptimum) {
  std::mt19937 rng(11);
  const int length = 60, num_d = 9;
  const float lambda = 3.0f;
  std::vector<float> costs = RandomCosts(length, num_d, rng);
  std::vector<DisparityIndex> gcp(length, kNoDisparity);
  for (int p = 0; p < length; p += 4) gcp[p] = DisparityIndex((p / 4) % num_d);
  gcp[1] = 2;  // neighbouring ground control points
  gcp[2] = 2;
  const DpResult dp = RunDp(costs, length, num_d, lambda, &gcp);
  // Independent truth: the reference with every other match of a ground control point forbidden.
  std::vector<float> constrained = costs;
  for (int p = 0; p < length; ++p)
    if (gcp[p] != kNoDisparity)
      for (int d = 0; d < num_d; ++d)
        if (d != gcp[p]) constrained[p * num_d + d] = kInf;
  const ScanlinePath reference = OptimizeScanline(constrained.data(), length, num_d, lambda);
  EXPECT_NEAR(dp.cost, reference.cost, 1e-3);
  EXPECT_EQ(dp.path, reference.disparity);
  for (int p = 0; p < length; ++p)
    if (gcp[p] != kNoDisparity) {
      EXPECT_EQ(dp.path[p], gcp[p]);
      EXPECT_EQ(dp.reliability[p], kInf);
    }
}

// What lets the relaxation re-solve only the ranges whose costs changed: between two ground
// control points the path and R' depend on that range alone, bit for bit, also with a tolerance,
// forbidden matches and neighbouring ground control points.
TEST(ReliabilityDpTest, RangeBetweenGroundControlPointsSolvesAloneExactlyAsInTheScanline) {
  std::mt19937 rng(5);
  const int length = 200, num_d = 40;
  for (const int tolerance : {0, 1, 3}) {
    std::vector<float> costs = RandomCosts(length, num_d, rng);
    for (int i = 0; i < 300; ++i) costs[rng() % costs.size()] = kInf;
    std::vector<DisparityIndex> gcp(length, kNoDisparity);
    for (const int p : {17, 18, 60, 61, 62, 120, 181}) gcp[p] = DisparityIndex(rng() % num_d);
    const DpResult full = RunDp(costs, length, num_d, 1.5f, &gcp, tolerance);
    const std::vector<std::pair<int, int>> ranges = {
        {0, 17}, {18, 60}, {62, 120}, {120, 181}, {181, length - 1}};
    for (const auto& [a, b] : ranges) {
      const std::vector<float> range_costs(costs.begin() + std::size_t(a) * num_d,
                                           costs.begin() + std::size_t(b + 1) * num_d);
      const std::vector<DisparityIndex> range_gcp(gcp.begin() + a, gcp.begin() + b + 1);
      const DpResult part = RunDp(range_costs, b - a + 1, num_d, 1.5f, &range_gcp, tolerance);
      for (int p = a; p <= b; ++p) {
        EXPECT_EQ(part.path[p - a], full.path[p]) << "tolerance " << tolerance << " p " << p;
        EXPECT_EQ(part.reliability[p - a], full.reliability[p])
            << "tolerance " << tolerance << " p " << p;
      }
    }
  }
}

TEST(ReliabilityDpTest, ThresholdKeepsOnlyReliableMatches) {
  std::mt19937 rng(5);
  const int length = 80, num_d = 6;
  const std::vector<float> costs = RandomCosts(length, num_d, rng);
  const DpResult dp = RunDp(costs, length, num_d, 1.0f);
  std::vector<DisparityIndex> partial(length);
  ThresholdPath(dp.path.data(), dp.reliability.data(), length, 2.0f, partial.data());
  int kept = 0;
  for (int p = 0; p < length; ++p) {
    if (dp.reliability[p] >= 2.0f) {
      EXPECT_EQ(partial[p], dp.path[p]);
      ++kept;
    } else {
      EXPECT_EQ(partial[p], kNoDisparity);
    }
  }
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, length);
}

TEST(ReliabilityDpTest, ForbiddenMatchesAreAvoidedAndFullyForbiddenPixelsAreNeverOutput) {
  const int length = 5, num_d = 3;
  std::vector<float> costs = {1,    0,    5,                 //
                              1,    0,    5,                 //
                              kInf, kInf, kInf, 5, kInf, 0,  //
                              5,    9,    0};
  const DpResult dp = RunDp(costs, length, num_d, 0.5f);
  EXPECT_EQ(dp.path[0], 1);
  EXPECT_EQ(dp.path[3], 2);
  EXPECT_EQ(dp.reliability[2], -kInf);
  EXPECT_TRUE(std::isfinite(dp.cost));
}

}  // namespace
}  // namespace rayset::stereo
