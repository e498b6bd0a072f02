// rayset stereo: reliability-based two-view matching (chapter 5) of a rectified pair.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/stereo_options.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/parallel.h"
#include "rayset/stereo/disparity_range.h"
#include "rayset/stereo/unambiguous_matching.h"

namespace rayset::cli {
namespace {

struct StereoArgs {
  std::string left, right, output, reliability, mode = "dense";
  DisparityRangeFlags range;
  stereo::DenseMatchingOptions options;
  int threads = 0;
  bool keep_slant_gaps = false;
  // Whether --lambdas, --max-iterations and --threshold were given: if not, each mode keeps its
  // own default.
  bool lambdas_given = false, iterations_given = false, threshold_given = false;
};

void RunStereo(StereoArgs& args) {
  CheckNotAnInput(args.output, {args.left, args.right});
  if (!args.reliability.empty()) {
    CheckNotAnInput(args.reliability, {args.left, args.right});
    CheckInput(args.reliability != args.output, "--reliability and -o name the same file {}",
               args.output);
  }
  const ImageU8 left = ReadImageRgb(args.left);
  const ImageU8 right = ReadImageRgb(args.right);
  CheckInput(left.width() == right.width() && left.height() == right.height(),
             "{} is {}x{} but {} is {}x{}", args.left, left.width(), left.height(), args.right,
             right.width(), right.height());
  args.options.unambiguous.close_slant_gaps = !args.keep_slant_gaps;
  if (args.mode == "unambiguous") {
    const stereo::RelaxationSchedule thesis = stereo::UnambiguousMatchingOptions().schedule;
    stereo::RelaxationSchedule& schedule = args.options.unambiguous.schedule;
    if (!args.lambdas_given) schedule.discontinuity_costs = thesis.discontinuity_costs;
    if (!args.iterations_given) schedule.max_iterations_per_stage = thesis.max_iterations_per_stage;
    if (!args.threshold_given) schedule.reliability_threshold = thesis.reliability_threshold;
  }
  SetNumThreads(args.threads);
  stereo::MatchingCostOptions& cost = args.options.unambiguous.cost;
  const GivenDisparityRange given_range = ParseDisparityRange(args.range);
  if (given_range.min) cost.min_disparity = *given_range.min;
  if (given_range.max) cost.max_disparity = *given_range.max;
  std::string range_line =
      fmt::format("disparity range {}–{} px (given)", cost.min_disparity, cost.max_disparity);
  if (!given_range.min || !given_range.max) {
    const stereo::DisparityRangeEstimate estimate =
        stereo::EstimateDisparityRange({{&left, &right}}, left.width() - 1);
    if (!given_range.min) cost.min_disparity = estimate.min_disparity;
    if (!given_range.max)
      cost.max_disparity = std::max(estimate.max_disparity, cost.min_disparity + 1);
    range_line = estimate.Describe();
  }
  args.options.Check(left.width());

  const auto start = std::chrono::steady_clock::now();
  const stereo::StereoResult result =
      args.mode == "dense" ? stereo::MatchDense(left, right, args.options)
                           : stereo::MatchUnambiguous(left, right, args.options.unambiguous);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WritePfm(args.output, result.left_disparity_px);
  if (!args.reliability.empty()) WritePfm(args.reliability, result.left_reliability);

  std::int64_t given = 0;
  for (int y = 0; y < left.height(); ++y)
    for (int x = 0; x < left.width(); ++x)
      given += std::isfinite(result.left_disparity_px.at(x, y));
  for (const stereo::StageReport& stage : result.stages)
    std::printf("stage lambda=%g: %d iterations, %lld matches\n", stage.discontinuity_cost,
                stage.iterations, static_cast<long long>(stage.matches));
  if (result.closed_slant_gaps > 0)
    std::printf("closed %lld one-pixel slant gaps (both views)\n",
                static_cast<long long>(result.closed_slant_gaps));
  std::printf("%s\n", range_line.c_str());
  for (const std::string& line :
       stereo::RangeEndWarnings(stereo::CountRangeEnds({result.left_disparity_px},
                                                       cost.min_disparity, cost.max_disparity),
                                cost.min_disparity, cost.max_disparity))
    std::fprintf(stderr, "%s\n", line.c_str());
  std::printf("%s: %.1f%% of pixels have a disparity (%s mode, %.2f s)\n", args.output.c_str(),
              100.0 * double(given) / (double(left.width()) * left.height()), args.mode.c_str(),
              seconds);
}

}  // namespace

void AddStereo(CLI::App& app) {
  auto args = std::make_shared<StereoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stereo",
      "Reliability-based stereo matching of a rectified pair (disparity = x_left - x_right)");
  stereo::UnambiguousMatchingOptions& u = args->options.unambiguous;
  cmd->add_option("LEFT", args->left, "Left image")->required();
  cmd->add_option("RIGHT", args->right, "Right image")->required();
  cmd->add_option("-o,--output", args->output, "Left disparity map (PFM, +inf where no value)")
      ->required();
  cmd->add_option("--mode", args->mode,
                  "dense: every pixel; unambiguous: only strongly consistent reliable matches")
      ->check(CLI::IsMember({"dense", "unambiguous"}))
      ->capture_default_str();
  cmd->add_option("--reliability", args->reliability,
                  "Also write the approximate reliability R' of each value (PFM)");
  AddThreadsOption(cmd, &args->threads);
  AddMatchingOptions(cmd, u, args->range);
  const stereo::RelaxationSchedule thesis = stereo::UnambiguousMatchingOptions().schedule;
  cmd->get_option("--lambdas")
      ->default_str(fmt::format("{} (unambiguous mode: {})",
                                fmt::join(u.schedule.discontinuity_costs, ","),
                                fmt::join(thesis.discontinuity_costs, ",")));
  cmd->get_option("--max-iterations")
      ->default_str(fmt::format("{} (unambiguous mode: {})", u.schedule.max_iterations_per_stage,
                                thesis.max_iterations_per_stage));
  cmd->get_option("--threshold")
      ->default_str(fmt::format("{} (unambiguous mode: {})", u.schedule.reliability_threshold,
                                thesis.reliability_threshold));
  cmd->add_flag("--keep-slant-gaps", args->keep_slant_gaps,
                "Unambiguous mode: leave the one-pixel gaps of slanted surfaces open (each value "
                "then strongly consistent)");
  cmd->add_option("--fill-lambda", args->options.fill_discontinuity_cost,
                  "Discontinuity cost of the dense mode's filling pass")
      ->capture_default_str();
  cmd->callback([args, cmd] {
    args->lambdas_given = cmd->count("--lambdas") > 0;
    args->iterations_given = cmd->count("--max-iterations") > 0;
    args->threshold_given = cmd->count("--threshold") > 0;
    RunStereo(*args);
  });
}

}  // namespace rayset::cli
