#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "rayset/core/error.h"
#include "rayset/render/field_disparities.h"
#include "rayset/stereo/matching_cost.h"
#include "rayset/stereo/relaxation_schedule.h"

namespace rayset::cli {

// --min-disp and --max-disp as given: a number of pixels, or "auto" (from sparse feature matches
// between the views, stereo/disparity_range.h).
struct DisparityRangeFlags {
  std::string min = "auto", max = "auto";
};

// One end as given: a whole number of pixels, or nullopt for "auto". Throws InputError naming
// `flag` for anything else.
inline std::optional<int> ParseDisparityBound(const std::string& text, const char* flag) {
  if (text == "auto") return std::nullopt;
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  CheckInput(used == text.size() && used > 0, "{} {}: give a whole number of pixels or auto", flag,
             text);
  return value;
}

// The ends given as numbers (nullopt: from the data). A given maximum with an automatic minimum
// starts the range at 0. Throws InputError for a value that is neither "auto" nor an integer.
struct GivenDisparityRange {
  std::optional<int> min, max;
};
inline GivenDisparityRange ParseDisparityRange(const DisparityRangeFlags& flags) {
  GivenDisparityRange range{ParseDisparityBound(flags.min, "--min-disp"),
                            ParseDisparityBound(flags.max, "--max-disp")};
  if (range.max && !range.min) range.min = 0;
  return range;
}

// Sets the ends of a field matching's range that the flags give; the others come from the data.
inline void ApplyDisparityRange(const DisparityRangeFlags& flags,
                                render::FieldDisparityOptions& options) {
  const GivenDisparityRange given = ParseDisparityRange(flags);
  options.auto_min_disparity = !given.min;
  options.auto_max_disparity = !given.max;
  if (given.min) options.multiview.cost.min_disparity = *given.min;
  if (given.max) options.multiview.cost.max_disparity = *given.max;
}

// The options that `rayset stereo` and `rayset mvs` share: the disparity range, the matching
// cost and the relaxation schedule. `Options` is UnambiguousMatchingOptions or
// MultiviewMatchingOptions, which both hold `cost` and `schedule`.
template <typename Options>
void AddMatchingOptions(CLI::App* cmd, Options& options, DisparityRangeFlags& range) {
  stereo::MatchingCostOptions& cost = options.cost;
  stereo::RelaxationSchedule& o = options.schedule;
  cmd->add_option("--min-disp", range.min,
                  "Smallest disparity searched (inclusive; auto: from sparse feature matches, "
                  "0 when --max-disp is given)")
      ->capture_default_str();
  cmd->add_option("--max-disp", range.max,
                  "Largest disparity searched (inclusive; auto: from sparse feature matches "
                  "between the views, with a margin)")
      ->capture_default_str();
  cmd->add_option("--lambdas", o.discontinuity_costs,
                  "Discontinuity cost of each relaxation stage (§5.3.1)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--threshold", o.reliability_threshold, "Reliability threshold (Fig. 5-4)")
      ->capture_default_str();
  cmd->add_option("--tolerance", o.reliability_tolerance,
                  "Alternate paths count only beyond this many disparities (0: Fig. 5-4 exactly)")
      ->capture_default_str();
  cmd->add_option("--max-iterations", o.max_iterations_per_stage, "Iterations per stage at most")
      ->capture_default_str();
  cmd->add_option("--occlusion-cost", o.occlusion_cost, "Cost of occluded matches (§5.3)")
      ->capture_default_str();
  cmd->add_option("--window-radius", cost.window_radius, "Radius of the cost aggregation box")
      ->capture_default_str();
  cmd->add_option("--truncation", cost.truncation,
                  "Truncation of each pixel's colour dissimilarity (intensity levels)")
      ->capture_default_str();
  cmd->add_option("--colour-weight", cost.colour_weight,
                  "Weight of the truncated colour dissimilarity in the matching cost")
      ->capture_default_str();
  cmd->add_option("--census-weight", cost.census_weight,
                  "Weight per differing bit of the census codes (0: colour only)")
      ->capture_default_str();
  cmd->add_option("--census-radius-x", cost.census_radius_x,
                  "Horizontal radius of the census window")
      ->capture_default_str();
  cmd->add_option("--census-radius-y", cost.census_radius_y, "Vertical radius of the census window")
      ->capture_default_str();
}

}  // namespace rayset::cli
