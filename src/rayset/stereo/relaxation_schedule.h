#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace rayset::stereo {

// The schedule of relaxation (§5.3.1) that two-view and multi-view matching share: stages with a
// discontinuity cost that grows from stage to stage and a fixed reliability threshold, so that
// support from reliable matches propagates into weakly or periodically textured areas without
// lowering the threshold. Each matcher sets its own defaults (unambiguous_matching.h,
// multiview_matching.h).
struct RelaxationSchedule {
  // λ of each stage, in cost units (§5.4.2: three stages, λ = 0, 1, 2).
  std::vector<float> discontinuity_costs = {0, 1, 2};
  // Reliability threshold on R' (Fig. 5-4), the same in every stage (§5.4.2: 2).
  float reliability_threshold = 2;
  // Alternate paths count only where they leave the best path by more than this many
  // disparities (ReliabilityDp::Solve; 0: Fig. 5-4 exactly).
  int reliability_tolerance = 0;
  // Iterations per stage at most (§5.3.1: "normally takes three to five iterations").
  int max_iterations_per_stage = 8;
  // A stage also ends when an iteration confirms no match, or fewer than this share of the
  // pixels: after three to five iterations each further one adds a tail of a few hundred matches
  // along occlusion edges that hardly changes density or error (Aloe, docs/stereo.md). Two-view
  // matching relaxes each scanline on its own and counts its pixels, so that there the default
  // ends a scanline's stage when an iteration confirms no match.
  float converged_fraction = 0.001f;
  // Cost given to the matches in a confirmed match's occlusion zone (§5.3, disparity-space
  // update); the thesis gives no value. Somewhat below the cost of a poor match: an occluded
  // pixel takes a background match only when it is a good one. It trades density for accuracy.
  float occlusion_cost = 4;

  // Throws InputError for an empty schedule, a negative λ or occlusion cost, a tolerance out of
  // range, no iterations, or a converged fraction outside [0, 1].
  void Check() const;
};

struct StageReport {
  float discontinuity_cost = 0;
  int iterations = 0;        // two-view matching: the most that any scanline took
  std::int64_t matches = 0;  // confirmed matches after the stage
};

// One stage over `pixels` pixels: `iterate()` performs one iteration and returns the matches it
// confirmed, until an iteration confirms none, fewer than the converged fraction of the pixels,
// or the stage has had its iterations. Returns the iterations.
int RunRelaxationStage(const RelaxationSchedule& schedule, std::int64_t pixels,
                       const std::function<std::int64_t()>& iterate);

// Runs the stages over `pixels` pixels: `iterate(λ)` performs one iteration and returns the
// matches it confirmed, `count_matches()` the matches held. Reports progress under `label`.
std::vector<StageReport> RunRelaxationStages(const RelaxationSchedule& schedule,
                                             std::int64_t pixels, const char* label,
                                             const std::function<std::int64_t(float)>& iterate,
                                             const std::function<std::int64_t()>& count_matches);

}  // namespace rayset::stereo
