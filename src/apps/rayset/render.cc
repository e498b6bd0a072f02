// rayset render: new views of a camera field (chapter 6) for wanted cameras or a camera path.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/stereo_options.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/io/video_io.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/render/camera_field_render.h"
#include "rayset/render/field_disparities.h"
#include "rayset/render/field_eval.h"

namespace rayset::cli {
namespace {

struct RenderArgs {
  std::string field, cameras, path, output, method = "combined";
  render::FieldRenderOptions options;
  DisparityRangeFlags range;
  bool debug = false, no_compute = false;
  int frames = 60;
  double fps = 24;
  int threads = 0;
};

// What a field without maps needs before rendering, settled before anything is written: the
// methods that need maps get them as `rayset mvs` would compute them (with this range), the
// other searching methods search the range the views' sparse matches give. Ends given on the
// command line are kept.
struct DisparityPlan {
  bool compute = false;
  render::FieldDisparityOptions matching;
  std::optional<stereo::DisparityRangeEstimate> estimate;
};

DisparityPlan PlanDisparities(const render::CameraField& field,
                              render::FieldRenderOptions* options) {
  DisparityPlan plan;
  plan.compute = !field.has_disparities() && render::NeedsDisparities(options->method);
  const bool searches = options->method == render::FieldMethod::kColorMatching ||
                        options->method == render::FieldMethod::kSweep;
  if (!plan.compute && (field.has_disparities() || !searches)) return plan;
  const bool min_given = options->min_disparity_px >= 0, max_given = options->max_disparity_px >= 0;
  render::FieldDisparityOptions& matching = plan.matching;
  matching.auto_min_disparity = !min_given && !max_given;
  matching.auto_max_disparity = !max_given;
  matching.multiview.cost.min_disparity =
      min_given ? int(std::floor(options->min_disparity_px)) : 0;
  if (max_given) matching.multiview.cost.max_disparity = int(std::ceil(options->max_disparity_px));
  matching = render::ResolveFieldDisparityRange(field, matching, &plan.estimate);
  if (!plan.compute) {
    options->min_disparity_px = matching.multiview.cost.min_disparity;
    options->max_disparity_px = matching.multiview.cost.max_disparity;
  }
  return plan;
}

// The options the flags give, checked.
render::FieldRenderOptions RenderOptionsOf(const RenderArgs& args) {
  render::FieldRenderOptions options = args.options;
  options.method = render::ParseFieldMethod(args.method);
  for (const auto& [text, flag, end] :
       {std::tuple(args.range.min, "--min-disp", &options.min_disparity_px),
        std::tuple(args.range.max, "--max-disp", &options.max_disparity_px)}) {
    if (const std::optional<int> given = ParseDisparityBound(text, flag)) {
      CheckInput(*given >= 0, "{} {}: a field's disparities are >= 0", flag, *given);
      *end = *given;
    }
  }
  options.Check();
  return options;
}

// The maps of a field that has none, as `rayset mvs` computes them, with what was done.
void ComputeMissingDisparities(const std::string& path, const DisparityPlan& plan,
                               render::CameraField* field) {
  const auto start = std::chrono::steady_clock::now();
  render::FieldDisparities maps =
      render::ComputeFieldDisparities(*field, plan.matching, "disparities");
  std::fprintf(stderr,
               "%s: no disparity maps: computed them as `rayset mvs` would (range %d–%d px, "
               "%.1f s)\n",
               path.c_str(), maps.min_disparity, maps.max_disparity,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  for (const std::string& line : maps.warnings) std::fprintf(stderr, "%s\n", line.c_str());
  field->SetDisparities(std::move(maps.disparity_px));
}

void RunRender(const RenderArgs& args) {
  CheckInput(args.cameras.empty() != args.path.empty(),
             "give exactly one of --cameras CAMS.json and --path (KEYS.json or orbit)");
  SetNumThreads(args.threads);
  render::FieldRenderOptions options = RenderOptionsOf(args);
  render::CameraField field = render::LoadCameraField(args.field);
  CheckInput(
      !render::NeedsDisparities(options.method) || field.has_disparities() || !args.no_compute,
      "{}: the {} method needs disparity maps and the field's frames name none (without "
      "--no-compute they are computed first, or compute them with `rayset mvs {} -o DIR` "
      "and render DIR/transforms.json)",
      args.field, ToString(options.method), args.field);

  // Every file the command reads, so that no output replaces one.
  std::vector<std::string> inputs = CameraSetFiles(args.field, ReadTransforms(args.field));
  const Intrinsics intrinsics = field.views()[0].camera.intrinsics();
  const auto read_cameras = [&](const std::string& path) {
    const CameraSet set = ReadTransforms(path, &intrinsics);
    for (const std::string& file : CameraSetFiles(path, set)) inputs.push_back(file);
    std::vector<PinholeCamera> cameras;
    for (const CameraFrame& frame : set.frames) cameras.push_back(frame.camera);
    return cameras;
  };
  std::vector<PinholeCamera> cameras;
  if (!args.cameras.empty())
    cameras = read_cameras(args.cameras);
  else if (args.path == "orbit")
    cameras = render::FieldOrbitPath(field, args.frames, intrinsics);
  else
    cameras = render::InterpolateCameraPath(read_cameras(args.path), args.frames);
  PrepareOutputDir(args.output, inputs);

  // Every file this run writes, checked before anything is written.
  std::vector<std::string> frame_paths, debug_paths;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    frame_paths.push_back(JoinPath(args.output, fmt::format("{:04d}.png", i)));
    debug_paths.push_back(JoinPath(args.output, fmt::format("{:04d}_debug.png", i)));
  }
  const std::string video_path = JoinPath(args.output, "path.mp4");
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    CheckNotAnInput(frame_paths[i], inputs);
    if (args.debug) CheckNotAnInput(debug_paths[i], inputs);
  }
  if (!args.path.empty()) CheckNotAnInput(video_path, inputs);
  DisparityPlan plan;
  try {
    plan = PlanDisparities(field, &options);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", args.field, e.what()));
  }
  // What the field is (given or inferred), once all input has been accepted.
  for (const std::string& line : field.layout().report)
    std::fprintf(stderr, "%s: %s\n", args.field.c_str(), line.c_str());
  if (plan.estimate)
    std::fprintf(stderr, "%s: %s\n", args.field.c_str(), plan.estimate->Describe().c_str());
  if (plan.compute) ComputeMissingDisparities(args.field, plan, &field);

  Progress progress("render", std::int64_t(cameras.size()));
  std::vector<ImageU8> video;
  std::int64_t holes = 0, no_data = 0, pixels = 0;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const render::FieldRendering rendering = render::RenderCameraField(field, cameras[i], options);
    const ImageU8 color = render::U8FromUnit(rendering.color);
    WriteImage(frame_paths[i], color);
    if (args.debug) WriteImage(debug_paths[i], render::FieldDebugImage(rendering));
    for (int y = 0; y < color.height(); ++y)
      for (int x = 0; x < color.width(); ++x) {
        holes += rendering.holes.at(x, y);
        no_data += rendering.no_data.at(x, y);
      }
    pixels += std::int64_t(color.width()) * color.height();
    if (!args.path.empty()) video.push_back(color);
    progress.Advance();
  }
  if (!video.empty()) WriteMp4(video_path, video, args.fps);
  std::printf("%s: %zu frames by %s (%.2f%% no data, %.2f%% holes)%s\n", args.output.c_str(),
              cameras.size(), ToString(options.method), 100.0 * double(no_data) / double(pixels),
              100.0 * double(holes) / double(pixels), video.empty() ? "" : ", path.mp4");
}

}  // namespace

void AddRender(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render new views of a camera field (transforms.json) for wanted cameras");
  render::FieldRenderOptions& o = args->options;
  cmd->add_option("FIELD", args->field, "The camera field's transforms.json")->required();
  cmd->add_option("--cameras", args->cameras,
                  "Wanted cameras (a transforms.json; intrinsics default to the field's)");
  cmd->add_option("--path", args->path,
                  "A camera path instead: keyframes (a transforms.json, interpolated smoothly) or "
                  "'orbit'; also writes DIR/path.mp4");
  cmd->add_option("-o,--output", args->output, "Output folder: 0000.png, 0001.png, ...")
      ->required();
  cmd->add_option("--method", args->method, "Renderer")
      ->check(CLI::IsMember({"linear", "drlf", "sweep", "color", "disparity", "combined"}))
      ->capture_default_str();
  cmd->add_option("--threshold", o.disparity.threshold,
                  "Rubber-sheet threshold t in units of δ (Eq. 6-10, §6.3.1)")
      ->capture_default_str();
  cmd->add_option("--focal-depth", o.drlf.focal_depth,
                  "DRLF focal surface depth from the support surface (world units)")
      ->capture_default_str();
  cmd->add_option("--aperture", o.drlf.aperture, "DRLF aperture radius in grid steps")
      ->capture_default_str();
  cmd->add_option("--min-disp", args->range.min,
                  "Smallest disparity searched, px (auto: from the maps, or from sparse feature "
                  "matches between the views)")
      ->capture_default_str();
  cmd->add_option("--max-disp", args->range.max,
                  "Largest disparity searched, px (auto: from the maps, or from sparse feature "
                  "matches between the views)")
      ->capture_default_str();
  cmd->add_flag("--no-compute", args->no_compute,
                "Refuse a field without disparity maps for the methods that need them, instead "
                "of computing them first (as `rayset mvs` would)");
  cmd->add_option("--window-radius", o.sweep.window_radius, "Plane-sweep window radius")
      ->capture_default_str();
  cmd->add_flag("--debug", args->debug,
                "Also write NNNN_debug.png: holes of disparity-searching in green (Fig. 6-10)");
  AddFramesOption(cmd, &args->frames, "Frames of a --path");
  AddFpsOption(cmd, &args->fps, "Frame rate of path.mp4");
  AddThreadsOption(cmd, &args->threads);
  cmd->callback([args] { RunRender(*args); });
}

}  // namespace rayset::cli
