#include "rayset/stereo/relaxation_schedule.h"

#include "rayset/core/error.h"
#include "rayset/core/progress.h"
#include "rayset/stereo/reliability_dp.h"

namespace rayset::stereo {

void RelaxationSchedule::Check() const {
  CheckInput(!discontinuity_costs.empty(), "the schedule of discontinuity costs is empty");
  for (const float lambda : discontinuity_costs)
    CheckInput(lambda >= 0, "discontinuity cost {} must be >= 0", lambda);
  CheckInput(occlusion_cost >= 0, "occlusion cost {} must be >= 0", occlusion_cost);
  ReliabilityDp::CheckTolerance(reliability_tolerance);
  CheckInput(max_iterations_per_stage > 0, "iterations per stage {} must be positive",
             max_iterations_per_stage);
  CheckInput(converged_fraction >= 0 && converged_fraction <= 1,
             "converged fraction {} must lie in [0, 1]", converged_fraction);
}

int RunRelaxationStage(const RelaxationSchedule& schedule, std::int64_t pixels,
                       const std::function<std::int64_t()>& iterate) {
  int iterations = 0;
  while (iterations < schedule.max_iterations_per_stage) {
    ++iterations;
    const std::int64_t confirmed = iterate();
    if (confirmed == 0 || double(confirmed) < schedule.converged_fraction * double(pixels)) break;
  }
  return iterations;
}

std::vector<StageReport> RunRelaxationStages(const RelaxationSchedule& schedule,
                                             std::int64_t pixels, const char* label,
                                             const std::function<std::int64_t(float)>& iterate,
                                             const std::function<std::int64_t()>& count_matches) {
  std::vector<StageReport> stages;
  const int max_iterations = schedule.max_iterations_per_stage;
  Progress progress(label, std::int64_t(schedule.discontinuity_costs.size()) * max_iterations);
  for (const float lambda : schedule.discontinuity_costs) {
    StageReport stage{lambda, 0, 0};
    stage.iterations = RunRelaxationStage(schedule, pixels, [&] {
      progress.Advance();
      return iterate(lambda);
    });
    progress.Advance(max_iterations - stage.iterations);
    stage.matches = count_matches();
    stages.push_back(stage);
  }
  return stages;
}

}  // namespace rayset::stereo
