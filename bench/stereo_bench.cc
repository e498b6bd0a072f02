// Reliability DP (Fig. 5-2, 5-4) against the O(L·D²) scanline optimisation (5.2.1), on
// Aloe-sized scanlines of random costs; the matching cost is the same for both, so timed on its
// own (BM_MatchingCost). Prints the speed ratio measured in the same run.
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "rayset/core/parallel.h"
#include "rayset/stereo/cost_volume.h"
#include "rayset/stereo/matching_cost.h"
#include "rayset/stereo/reliability_dp.h"
#include "rayset/stereo/scanline_optimization.h"

namespace {

using rayset::stereo::DisparityIndex;

std::vector<float> RandomCosts(std::size_t count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> uniform(0.0f, 20.0f);
  std::vector<float> costs(count);
  for (float& c : costs) c = uniform(rng);
  return costs;
}

constexpr int kWidth = 641;  // Aloe at half size: 641×555
constexpr float kLambda = 2.0f;

// One scanline of `range(0)` disparities.
void BM_ReliabilityDp(benchmark::State& state) {
  const int num_d = int(state.range(0));
  const std::vector<float> costs = RandomCosts(std::size_t(kWidth) * num_d);
  rayset::stereo::ReliabilityDp dp;
  std::vector<DisparityIndex> path(kWidth);
  std::vector<float> reliability(kWidth);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        dp.Solve(costs.data(), kWidth, num_d, kLambda, nullptr, path.data(), reliability.data()));
  }
  state.SetItemsProcessed(state.iterations() * kWidth * num_d);
}

void BM_ScanlineOptimization(benchmark::State& state) {
  const int num_d = int(state.range(0));
  const std::vector<float> costs = RandomCosts(std::size_t(kWidth) * num_d);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        rayset::stereo::OptimizeScanline(costs.data(), kWidth, num_d, kLambda).cost);
  }
  state.SetItemsProcessed(state.iterations() * kWidth * num_d);
}

// A whole Aloe-sized cost volume, 641×555×96, scanlines in parallel (2 threads).
void BM_ReliabilityDpVolume(benchmark::State& state) {
  constexpr int kHeight = 555, kD = 96;
  const std::vector<float> costs = RandomCosts(std::size_t(kWidth) * kHeight * kD);
  std::vector<DisparityIndex> path(std::size_t(kWidth) * kHeight);
  std::vector<float> reliability(path.size());
  rayset::SetNumThreads(2);
  for (auto _ : state) {
    rayset::ParallelFor(0, kHeight, [&](std::int64_t y) {
      thread_local rayset::stereo::ReliabilityDp dp;
      const std::size_t row = std::size_t(y) * kWidth;
      dp.Solve(costs.data() + row * kD, kWidth, kD, kLambda, nullptr, path.data() + row,
               reliability.data() + row);
    });
    benchmark::ClobberMemory();
  }
}

// A pair of random RGB images of Aloe's size at half resolution.
std::pair<rayset::ImageU8, rayset::ImageU8> RandomAloeSizedPair() {
  constexpr int kHeight = 555;
  std::mt19937 rng(1);
  rayset::ImageU8 left(kWidth, kHeight, 3), right(kWidth, kHeight, 3);
  for (rayset::ImageU8* image : {&left, &right})
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < 3 * kWidth; ++x) image->row(y)[x] = std::uint8_t(rng());
  return {std::move(left), std::move(right)};
}

// The default matching cost options over the range of Aloe at half size.
rayset::stereo::MatchingCostOptions AloeHalfSizeRange() {
  rayset::stereo::MatchingCostOptions options;
  options.min_disparity = 16;
  options.max_disparity = 111;
  return options;
}

// The default matching cost of an Aloe-sized pair of random RGB images, d = 16 … 111 (the
// range of Aloe at half size), on 2 threads.
void BM_MatchingCost(benchmark::State& state) {
  const auto [left, right] = RandomAloeSizedPair();
  const rayset::stereo::MatchingCostOptions options = AloeHalfSizeRange();
  rayset::SetNumThreads(2);
  for (auto _ : state) {
    const rayset::stereo::CostVolume volume = ComputeMatchingCost(left, right, options);
    benchmark::DoNotOptimize(volume.row(0));
  }
}

// The same pair's costs as the two-view matchers receive them: 16-bit codes, a row at a time.
void BM_QuantizedMatchingCost(benchmark::State& state) {
  const auto [left, right] = RandomAloeSizedPair();
  const rayset::stereo::MatchingCostOptions options = AloeHalfSizeRange();
  rayset::SetNumThreads(2);
  for (auto _ : state) {
    ForEachQuantizedCostRow(left, right, options, [](int, const std::uint16_t* codes) {
      benchmark::DoNotOptimize(codes);
    });
  }
}

BENCHMARK(BM_ReliabilityDp)->Name("BM_ReliabilityDp/641")->Arg(96)->Arg(128)->Arg(240);
BENCHMARK(BM_ScanlineOptimization)->Name("BM_ScanlineOptimization/641")->Arg(96)->Arg(128);
BENCHMARK(BM_ReliabilityDpVolume)
    ->Name("BM_ReliabilityDp/641x555x96")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MatchingCost)
    ->Name("BM_MatchingCost/641x555x96")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_QuantizedMatchingCost)
    ->Name("BM_QuantizedMatchingCost/641x555x96")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Keeps each run's real time per iteration, to print the ratio of the two kernels.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration || run.aggregate_name == "median")
        times_[run.benchmark_name()] = run.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void PrintRatios() const {
    for (const char* d : {"96", "128"}) {
      const auto dp = Find(std::string("BM_ReliabilityDp/641/") + d);
      const auto so = Find(std::string("BM_ScanlineOptimization/641/") + d);
      if (dp > 0 && so > 0)
        std::printf("D = %s: O(L·D²) scanline optimisation / reliability DP = %.1fx\n", d, so / dp);
    }
  }

 private:
  double Find(const std::string& prefix) const {
    for (const auto& [name, time] : times_)
      if (name.rfind(prefix, 0) == 0) return time;
    return 0;
  }
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
