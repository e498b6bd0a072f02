// rayset mvs: a disparity map for every view of a camera field, by reliability-based matching
// (chapter 5): multi-view matching (§5.3.2) of a planar field, rectified neighbouring pairs of
// a cylindrical one (render/field_disparities.h).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/stereo_options.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/parallel.h"
#include "rayset/render/camera_field_views.h"
#include "rayset/render/field_disparities.h"

namespace rayset::cli {
namespace {
namespace fs = std::filesystem;

struct MvsArgs {
  std::string field, output_dir;
  DisparityRangeFlags range;
  render::FieldDisparityOptions options;
  bool vertical = false, no_fill = false;
  int threads = 0;
};

// The field as read, the files it names, and each frame's view in the field's grid order.
struct MvsInput {
  CameraSet set;
  render::CameraField field;
  std::vector<std::string> paths;
  std::vector<std::size_t> view_of_frame;
};

MvsInput ReadInput(const std::string& path) {
  CameraSet set = ReadTransforms(path);
  CheckInput(set.frames.size() >= 2, "{}: a camera field needs at least 2 frames, it has {}", path,
             set.frames.size());
  MvsInput input{set, render::LoadCameraField(path), CameraSetFiles(path, set), {}};
  for (std::size_t s = 0; s < set.frames.size(); ++s) {
    const auto [col, row] = input.field.layout().grid[s];
    input.view_of_frame.push_back(std::size_t(row) * input.field.columns() + col);
  }
  return input;
}

// Every file the command writes, each checked against the inputs before anything is written.
struct MvsOutput {
  std::string image_dir, transforms;
  std::vector<std::string> image_copies, maps;
};

MvsOutput PlanOutput(const std::string& dir, const MvsInput& input) {
  PrepareOutputDir(dir, input.paths);
  MvsOutput out{JoinPath(dir, "images"), JoinPath(dir, "transforms.json"), {}, {}};
  CheckNotAnInput(out.transforms, input.paths);
  for (std::size_t s = 0; s < input.set.frames.size(); ++s) {
    const std::string ext = fs::path(input.set.frames[s].image_path).extension().string();
    out.image_copies.push_back(JoinPath(out.image_dir, fmt::format("{:04d}{}", s, ext)));
    out.maps.push_back(JoinPath(dir, fmt::format("{:04d}_disparity.pfm", s)));
    CheckNotAnInput(out.image_copies.back(), input.paths);
    CheckNotAnInput(out.maps.back(), input.paths);
  }
  return out;
}

// The matching options the flags give, with the range resolved: the ends not given come from
// sparse matches between the views (`estimate`).
render::FieldDisparityOptions MatchingOptions(
    const MvsArgs& args, const render::CameraField& field,
    std::optional<stereo::DisparityRangeEstimate>* estimate) {
  render::FieldDisparityOptions options = args.options;
  ApplyDisparityRange(args.range, options);
  options.multiview.vertical_pairs = args.vertical;
  options.multiview.fill = !args.no_fill;
  options = render::ResolveFieldDisparityRange(field, options, estimate);
  if (field.surface().kind() == "plane") options.multiview.Check(field.width(), field.height());
  return options;
}

// The images copied, the maps written (frames in their input order), and the field naming them.
void WriteOutput(const MvsOutput& out, const std::string& dir,
                 const render::FieldDisparities& result, MvsInput& input) {
  PrepareOutputDir(out.image_dir, input.paths);
  for (std::size_t s = 0; s < input.set.frames.size(); ++s) {
    CameraFrame& frame = input.set.frames[s];
    std::error_code error;
    fs::copy_file(frame.image_path, out.image_copies[s], fs::copy_options::overwrite_existing,
                  error);
    CheckInput(!error, "{}: cannot copy {} ({})", out.image_copies[s], frame.image_path,
               error.message());
    WritePfm(out.maps[s], result.disparity_px[input.view_of_frame[s]]);
    frame.image_path = out.image_copies[s];
    frame.disparity_path = out.maps[s];
    frame.grid = input.field.layout().grid[s];
  }
  input.set.base_dir = dir;
  WriteTransforms(out.transforms, input.set);
}

void Report(const MvsOutput& out, const render::FieldDisparities& result,
            const render::CameraField& field,
            const std::optional<stereo::DisparityRangeEstimate>& estimate, double seconds) {
  for (const stereo::StageReport& stage : result.stages)
    std::printf("stage lambda=%g: %d iterations, %lld matches in all views\n",
                stage.discontinuity_cost, stage.iterations, static_cast<long long>(stage.matches));
  std::printf("%s\n", estimate ? estimate->Describe().c_str()
                               : fmt::format("disparity range {}–{} px (given)",
                                             result.min_disparity, result.max_disparity)
                                     .c_str());
  for (const std::string& line : result.warnings) std::fprintf(stderr, "%s\n", line.c_str());
  std::int64_t matched = 0, given = 0;
  for (std::size_t v = 0; v < result.disparity_px.size(); ++v)
    for (int y = 0; y < field.height(); ++y)
      for (int x = 0; x < field.width(); ++x) {
        matched += std::isfinite(result.matched_px[v].at(x, y));
        given += std::isfinite(result.disparity_px[v].at(x, y));
      }
  const double pixels = double(field.width()) * field.height() * double(field.views().size());
  std::printf(
      "%s: %zu disparity maps from %d pairs (%.1f%% of pixels matched, %.1f%% given, %.2f s); "
      "disparity in pixels between horizontally adjacent cameras (baseline %.4g)\n",
      out.transforms.c_str(), field.views().size(), result.num_pairs,
      100 * double(matched) / pixels, 100 * double(given) / pixels, seconds, field.baseline());
}

void RunMvs(const MvsArgs& args) {
  SetNumThreads(args.threads);
  MvsInput input = ReadInput(args.field);
  std::optional<stereo::DisparityRangeEstimate> estimate;
  render::FieldDisparityOptions options;
  try {
    options = MatchingOptions(args, input.field, &estimate);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", args.field, e.what()));
  }
  const MvsOutput out = PlanOutput(args.output_dir, input);
  for (const std::string& line : input.field.layout().report)
    std::fprintf(stderr, "%s: %s\n", args.field.c_str(), line.c_str());

  const auto start = std::chrono::steady_clock::now();
  render::FieldDisparities result;
  try {
    result = render::ComputeFieldDisparities(input.field, options, "mvs");
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", args.field, e.what()));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteOutput(out, args.output_dir, result, input);
  Report(out, result, input.field, estimate, seconds);
}

}  // namespace

void AddMvs(CLI::App& app) {
  auto args = std::make_shared<MvsArgs>();
  stereo::MultiviewMatchingOptions& o = args->options.multiview;
  CLI::App* cmd = app.add_subcommand(
      "mvs",
      "Reliability-based matching of a camera field (planar: multi-view; cylindrical: "
      "rectified neighbouring pairs): DIR/NNNN_disparity.pfm for every view (px between "
      "horizontally adjacent cameras, +inf where no value), DIR/images/, and "
      "DIR/transforms.json naming them");
  cmd->add_option("FIELD", args->field, "Camera field (transforms.json)")->required();
  cmd->add_option("-o,--output", args->output_dir, "Output folder")->required();
  AddMatchingOptions(cmd, o, args->range);
  cmd->add_flag("--vertical", args->vertical,
                "Planar fields: also pair each view with its neighbours above and below "
                "(default: left and right only)");
  cmd->add_flag("--no-fill", args->no_fill,
                "Planar fields: leave pixels without a confirmed match at +inf (no median "
                "filling)");
  cmd->add_option("--fill-radius", o.fill_radius, "Radius of the median filter's window")
      ->capture_default_str();
  AddThreadsOption(cmd, &args->threads);
  cmd->callback([args] { RunMvs(*args); });
}

}  // namespace rayset::cli
