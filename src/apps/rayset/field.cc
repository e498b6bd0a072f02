// rayset field: inspect and evaluate camera fields (chapter 6).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/parallel.h"
#include "rayset/render/field_eval.h"

namespace rayset::cli {
namespace {

struct FieldArgs {
  std::string field, cameras, output;
  std::vector<std::string> methods;
  render::FieldEvalOptions options;
  int threads = 0;
};

void RunInfo(const FieldArgs& args) {
  const render::CameraField field = render::LoadCameraField(args.field);
  std::printf("%s: %d x %d views of %dx%d, %s\n", args.field.c_str(), field.columns(), field.rows(),
              field.width(), field.height(),
              field.has_disparities()
                  ? fmt::format("disparities {:.3g} to {:.3g} px", field.min_disparity_px(),
                                field.max_disparity_px())
                        .c_str()
                  : "no disparity maps");
  for (const std::string& line : field.layout().report) std::printf("  %s\n", line.c_str());
}

void RunEval(const FieldArgs& args) {
  SetNumThreads(args.threads);
  render::FieldEvalOptions options = args.options;
  if (!args.methods.empty()) {
    options.methods.clear();
    for (const std::string& name : args.methods)
      options.methods.push_back(render::ParseFieldMethod(name));
  }
  options.Check();
  const render::CameraField field = render::LoadCameraField(args.field);
  const std::vector<render::HeldOutView> views = render::LoadHeldOutViews(args.cameras, field);
  if (!args.output.empty()) PrepareOutputDir(args.output, {args.field, args.cameras});
  for (const std::string& line : field.layout().report)
    std::fprintf(stderr, "%s: %s\n", args.field.c_str(), line.c_str());
  const render::FieldEvaluation evaluation = render::EvaluateCameraField(field, views, options);
  std::printf("%zu held-out views of %s\n%s", views.size(), args.field.c_str(),
              render::FormatFieldEvaluation(evaluation).c_str());
  if (args.output.empty()) return;
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::vector<ImageU8> row = {views[v].truth};
    for (const ImageU8& image : evaluation.images[v]) row.push_back(image);
    const std::string path = JoinPath(args.output, fmt::format("view{:04d}.png", v));
    CheckNotAnInput(path, {args.field, args.cameras});
    WriteImage(path, render::SideBySide(row));
  }
  std::printf("side-by-side pictures (truth, then the methods in table order) in %s\n",
              args.output.c_str());
}

}  // namespace

void AddField(CLI::App& app) {
  auto args = std::make_shared<FieldArgs>();
  CLI::App* cmd = app.add_subcommand("field", "Camera fields: inspect and evaluate");
  cmd->require_subcommand(1);

  CLI::App* info = cmd->add_subcommand("info", "Print the surface and grid a field forms");
  info->add_option("FIELD", args->field, "The camera field's transforms.json")->required();
  info->callback([args] { RunInfo(*args); });

  CLI::App* eval = cmd->add_subcommand(
      "eval", "Render held-out cameras with every method; PSNR and SSIM against their images");
  render::FieldRenderOptions& o = args->options.render;
  eval->add_option("FIELD", args->field, "The camera field's transforms.json")->required();
  eval->add_option("CAMS", args->cameras, "Held-out cameras with their images (transforms.json)")
      ->required();
  eval->add_option("--methods", args->methods,
                   "Methods to score (default all: linear,drlf,sweep,color,disparity,combined)")
      ->delimiter(',');
  eval->add_option("--threshold", o.disparity.threshold,
                   "Rubber-sheet threshold t in units of δ (Eq. 6-10)")
      ->capture_default_str();
  eval->add_option("--aperture", o.drlf.aperture, "DRLF aperture radius in grid steps")
      ->capture_default_str();
  eval->add_option("--focal-levels", args->options.drlf_focal_levels,
                   "DRLF focal depths tried; the best is reported")
      ->capture_default_str();
  eval->add_option("--min-disp", o.min_disparity_px, "Smallest disparity searched, px");
  eval->add_option("--max-disp", o.max_disparity_px, "Largest disparity searched, px");
  eval->add_option("-o,--output", args->output,
                   "Also write side-by-side pictures (truth, then each method) to this folder");
  AddThreadsOption(eval, &args->threads);
  eval->callback([args] { RunEval(*args); });
}

}  // namespace rayset::cli
