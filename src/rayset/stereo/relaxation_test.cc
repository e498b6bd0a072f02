#include "rayset/stereo/relaxation.h"

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/stereo/relaxation_schedule.h"

namespace rayset::stereo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// §5.3 written out plainly: every iteration writes both views' updated disparity spaces in
// full and solves whole scanlines, with none of ScanlineRelaxation's shortcuts (costs updated
// as they are read, re-solving only changed ranges or pixels).
class PlainRelaxation {
 public:
  PlainRelaxation(const ScanlineRelaxation::Parameters& p, const std::vector<std::uint16_t>& codes)
      : p_(p), codes_(codes), left_(p.width, kNoDisparity), right_(p.width, kNoDisparity) {}

  int Iterate(float lambda, float threshold) {
    const int w = p_.width, n = p_.num_disparities;
    std::vector<float> left_costs(std::size_t(w) * n), right_costs(left_costs.size());
    for (int x = 0; x < w; ++x)
      for (int j = 0; j < n; ++j) {
        left_costs[std::size_t(x) * n + j] = LeftCell(x, j);
        right_costs[std::size_t(x) * n + j] = RightCell(x, j);
      }
    std::vector<DisparityIndex> left_path(w), right_path(w);
    std::vector<float> left_rel(w), right_rel(w);
    dp_.Solve(left_costs.data(), w, n, lambda, left_.data(), left_path.data(), left_rel.data(),
              p_.reliability_tolerance);
    dp_.Solve(right_costs.data(), w, n, lambda, right_.data(), right_path.data(), right_rel.data(),
              p_.reliability_tolerance);
    int confirmed = 0;
    const std::vector<DisparityIndex> right_before = right_;
    for (int x = 0; x < w; ++x) {
      const int k = left_path[x], q = x - p_.min_disparity - k;
      if (left_[x] != kNoDisparity || left_rel[x] < threshold || q < 0 ||
          right_before[q] != kNoDisparity || right_rel[q] < threshold || right_path[q] != k)
        continue;
      left_[x] = right_[q] = DisparityIndex(k);
      ++confirmed;
    }
    return confirmed;
  }

  void CompleteLeft(float lambda, DisparityIndex* full, float* reliability) {
    const int w = p_.width, n = p_.num_disparities;
    std::vector<float> costs(std::size_t(w) * n);
    for (int x = 0; x < w; ++x)
      for (int j = 0; j < n; ++j) costs[std::size_t(x) * n + j] = LeftCell(x, j);
    dp_.Solve(costs.data(), w, n, lambda, left_.data(), full, reliability,
              p_.reliability_tolerance);
  }

  const std::vector<DisparityIndex>& left() const { return left_; }
  const std::vector<DisparityIndex>& right() const { return right_; }

 private:
  float Code(int x, int j) const {
    return float(codes_[std::size_t(x) * p_.num_disparities + j]) * p_.cost_per_code;
  }
  // Eq. 5-2's zones of the partner's match k: occlusion below it, inhibition above.
  float Zoned(float cost, DisparityIndex k, int j) const {
    if (k == kNoDisparity || j == k) return cost;
    return j < k ? p_.occlusion_cost : kInf;
  }
  // Left pixel x with right pixel x − d_min − j.
  float LeftCell(int x, int j) const {
    const int q = x - p_.min_disparity - j;
    return Zoned(Code(x, j), q >= 0 ? right_[q] : kNoDisparity, j);
  }
  // Right pixel q with left pixel q + d_min + j; past the row it is occluded.
  float RightCell(int q, int j) const {
    const int x = q + p_.min_disparity + j;
    return x < p_.width ? Zoned(Code(x, j), left_[x], j) : p_.occlusion_cost;
  }

  ScanlineRelaxation::Parameters p_;
  const std::vector<std::uint16_t>& codes_;
  std::vector<DisparityIndex> left_, right_;
  ReliabilityDp dp_;
};

// A scanline of codes with a piecewise constant true disparity, low codes near it and 7 above it,
// noise elsewhere, and the largest code where the right pixel lies outside (as the cost volume
// has).
std::vector<std::uint16_t> RandomScanline(int width, int min_d, int num_d, std::mt19937& rng) {
  std::uniform_int_distribution<int> noise(0, 3000), jump(0, 11), level(0, num_d - 1);
  std::vector<std::uint16_t> codes(std::size_t(width) * num_d);
  int truth = level(rng);
  for (int x = 0; x < width; ++x) {
    if (jump(rng) == 0) truth = level(rng);
    for (int j = 0; j < num_d; ++j) {
      // A second, weaker minimum 7 disparities away, as periodic texture gives.
      const int distance = std::min(std::abs(j - truth), std::abs(j - truth - 7) + 1);
      int code = std::min(distance, 4) * 600 + noise(rng);
      if (x - min_d - j < 0) code = 65535;
      codes[std::size_t(x) * num_d + j] = std::uint16_t(code);
    }
  }
  return codes;
}

TEST(ScanlineRelaxationTest, MatchesThePlainRelaxationExactly) {
  std::mt19937 rng(7);
  RelaxationSchedule schedule;
  schedule.reliability_threshold = 0.5f;
  schedule.max_iterations_per_stage = 8;
  int matched = 0;
  for (const int tolerance : {0, 1, 8})  // 8: wider than the lanes, solved in ranges at λ = 0
    for (int trial = 0; trial < 6; ++trial) {
      const int width = 250 + 37 * trial, min_d = trial % 3, num_d = 20 + 5 * trial;
      const std::vector<std::uint16_t> codes = RandomScanline(width, min_d, num_d, rng);
      const ScanlineRelaxation::Parameters p{width, min_d, num_d, 1.0f / 1000, 1.5f, tolerance};
      ScanlineRelaxation fast;
      fast.Reset(p, codes.data());
      PlainRelaxation plain(p, codes);
      for (const float lambda : {0.0f, 0.5f, 1.0f}) {
        const int iterations = RunRelaxationStage(schedule, width, [&] {
          const int confirmed = fast.Iterate(lambda, schedule.reliability_threshold);
          EXPECT_EQ(confirmed, plain.Iterate(lambda, schedule.reliability_threshold));
          return confirmed;
        });
        EXPECT_GE(iterations, 1);
        ASSERT_EQ(fast.left(), plain.left()) << "tolerance " << tolerance << " trial " << trial;
        ASSERT_EQ(fast.right(), plain.right()) << "tolerance " << tolerance << " trial " << trial;
      }
      std::vector<DisparityIndex> full(width), plain_full(width);
      std::vector<float> reliability(width), plain_reliability(width);
      fast.CompleteLeft(4, full.data(), reliability.data());
      plain.CompleteLeft(4, plain_full.data(), plain_reliability.data());
      EXPECT_EQ(full, plain_full);
      EXPECT_EQ(reliability, plain_reliability);
      for (const DisparityIndex k : fast.left()) matched += k != kNoDisparity;
    }
  EXPECT_GT(matched, 600);  // of 1845 pixels: the relaxation found matches to compare
}

// Left pixels 20 and 21 both prefer right pixel 18, which prefers 20. Once <20, 18> is confirmed,
// its inhibition zone forbids 21's best match; 21 must be solved again within the same λ = 0
// stage, where its second choice, right pixel 20, agrees with it.
TEST(ScanlineRelaxationTest, AnInhibitedBestMatchIsSolvedAgainWithinTheStage) {
  const int width = 40, num_d = 4;
  std::vector<std::uint16_t> codes(width * num_d, 3000);
  const auto cell = [&](int x, int j) -> std::uint16_t& { return codes[x * num_d + j]; };
  cell(20, 2) = 0;     // left 20 – right 18
  cell(21, 3) = 500;   // left 21 – right 18
  cell(21, 1) = 1500;  // left 21 – right 20
  const ScanlineRelaxation::Parameters p{width, 0, num_d, 1.0f / 1000, 2.5f, 0};
  ScanlineRelaxation relaxation;
  relaxation.Reset(p, codes.data());
  EXPECT_EQ(relaxation.Iterate(0, 0.5f), 1);
  EXPECT_EQ(relaxation.left()[20], 2);
  EXPECT_EQ(relaxation.left()[21], kNoDisparity);
  EXPECT_EQ(relaxation.Iterate(0, 0.5f), 1);
  EXPECT_EQ(relaxation.left()[21], 1);
  EXPECT_EQ(relaxation.right()[20], 1);
}

}  // namespace
}  // namespace rayset::stereo
