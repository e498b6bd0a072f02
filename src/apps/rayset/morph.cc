// rayset morph: layer-based morphing (4.3) of two images, with the feature-based morph and the
// cross-dissolve as alternatives; one in-between frame, or a sequence and an MP4.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/video_io.h"
#include "rayset/core/progress.h"
#include "rayset/morph/cross_dissolve.h"
#include "rayset/morph/feature_morph.h"
#include "rayset/morph/layer_morph.h"

namespace rayset::cli {
namespace {

struct MorphArgs {
  std::string a, b, regions, output, method = "layer", layers_dir, outline = "linear";
  double t = 0.5;
  int frames = 0;
  double fps = 12;
};

// Renders frames of one method; the layer-based morph builds its multi-layered images once.
class Morpher {
 public:
  Morpher(const MorphArgs& args, const ImageU8& a, const ImageU8& b,
          std::optional<morph::MorphRegions> regions)
      : method_(args.method), a_(a), b_(b), regions_(std::move(regions)) {
    morph::LayerMorphOptions options;
    if (args.outline == "vertex-path") options.outline = morph::OutlineBlend::kVertexPath;
    if (method_ == "layer") layer_.emplace(a, b, *regions_, options);
  }
  ImageU8 Render(double t) const {
    if (method_ == "layer") return layer_->Render(t);
    if (method_ == "feature") return morph::FeatureMorph(a_, b_, *regions_, t);
    return morph::CrossDissolve(a_, b_, t);
  }
  const morph::LayerMorph* layer() const { return layer_ ? &*layer_ : nullptr; }

 private:
  std::string method_;
  ImageU8 a_, b_;
  std::optional<morph::MorphRegions> regions_;
  std::optional<morph::LayerMorph> layer_;
};

void RunMorph(const MorphArgs& args) {
  std::vector<std::string> inputs = {args.a, args.b};
  if (!args.regions.empty()) inputs.push_back(args.regions);
  CheckInput(args.method == "dissolve" || !args.regions.empty(),
             "--method {} needs --regions R.json", args.method);
  if (args.frames == 0) {
    morph::CheckMorphT(args.t);
    CheckNotAnInput(args.output, inputs);
  } else {
    PrepareOutputDir(args.output, inputs);
  }
  if (!args.layers_dir.empty()) {
    CheckInput(args.method == "layer", "--layers needs --method layer");
    PrepareOutputDir(args.layers_dir, inputs);
  }
  const ImageU8 a = ReadImageRgb(args.a);
  const ImageU8 b = ReadImageRgb(args.b);
  CheckInput(a.width() == b.width() && a.height() == b.height(), "{} is {}x{} but {} is {}x{}",
             args.a, a.width(), a.height(), args.b, b.width(), b.height());
  std::optional<morph::MorphRegions> regions;
  if (!args.regions.empty()) regions = morph::ReadMorphRegions(args.regions);
  const Morpher morpher(args, a, b, std::move(regions));

  if (const morph::LayerMorph* layer = morpher.layer();
      layer != nullptr && !args.layers_dir.empty()) {
    const morph::MorphRegions& r = layer->regions();
    for (std::size_t n = 0; n < r.layers.size(); ++n) {
      for (auto [side, image] :
           {std::pair{"a", &layer->layered().a}, std::pair{"b", &layer->layered().b}}) {
        const std::string stem = fmt::format("{}_{}_{}", side, n, r.layers[n].name);
        WriteImage(JoinPath(args.layers_dir, stem + ".png"),
                   morph::U8FromUnitFloat(image->layers[n]));
        WriteImage(JoinPath(args.layers_dir, stem + "_support.png"),
                   morph::U8FromUnitFloat(image->support[n]));
      }
    }
  }

  if (args.frames == 0) {
    WriteImage(args.output, morpher.Render(args.t));
    std::printf("%s: %s morph at t = %g\n", args.output.c_str(), args.method.c_str(), args.t);
    return;
  }
  std::vector<ImageU8> frames;
  Progress progress("morph", args.frames);
  for (int k = 0; k < args.frames; ++k) {
    frames.push_back(morpher.Render(double(k) / (args.frames - 1)));
    WriteImage(JoinPath(args.output, fmt::format("{:04d}.png", k)), frames.back());
    progress.Advance();
  }
  const std::string video = JoinPath(args.output, "morph.mp4");
  const std::string codec = WriteMp4(video, frames, args.fps);
  std::printf("%s: %d frames (%s morph, t = 0 to 1); %s (%s)\n", args.output.c_str(), args.frames,
              args.method.c_str(), video.c_str(), codec.c_str());
}

}  // namespace

void AddMorph(CLI::App& app) {
  auto args = std::make_shared<MorphArgs>();
  CLI::App* cmd = app.add_subcommand(
      "morph", "Layer-based morphing (4.3): an in-between frame of two images, or a sequence");
  cmd->add_option("A", args->a, "Image A (t = 0)")->required();
  cmd->add_option("B", args->b, "Image B (t = 1), the same size")->required();
  cmd->add_option("--regions", args->regions,
                  "Regions and layers, R.json (docs/morph.md); not needed by dissolve");
  cmd->add_option("-o,--output", args->output,
                  "Output image; with --frames, a folder for 0000.png ... and morph.mp4")
      ->required();
  CLI::Option* t =
      cmd->add_option("--t", args->t, "In-between parameter in [0, 1]")->capture_default_str();
  // 0 (not given): one frame at --t; --help shows no default outside the range.
  AddFramesOption(cmd, &args->frames, "Write N frames, t = 0 to 1, and an MP4", 2)
      ->excludes(t)
      ->default_str("");
  AddFpsOption(cmd, &args->fps, "Frame rate of the MP4");
  cmd->add_option("--method", args->method,
                  "layer: layer-based (4.3); feature: one Beier-Neely warp with all segments; "
                  "dissolve: cross-dissolve")
      ->check(CLI::IsMember({"layer", "feature", "dissolve"}))
      ->capture_default_str();
  cmd->add_option("--outline", args->outline,
                  "How region outlines move (layer method): linear, or vertex-path (Sederberg "
                  "et al.'s blending of edge lengths and angles, for turning outlines)")
      ->check(CLI::IsMember({"linear", "vertex-path"}))
      ->capture_default_str();
  cmd->add_option("--layers", args->layers_dir,
                  "Also write each reference's layer images and support images to this folder");
  cmd->callback([args] { RunMorph(*args); });
}

}  // namespace rayset::cli
