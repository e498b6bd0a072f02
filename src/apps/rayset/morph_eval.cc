// rayset morph-eval: the morph evaluation against truth on the built-in two-view scene with a
// visibility change (render/morph_synthetic_scene.h): inputs, the three methods, difference
// images and PSNR, over the whole frame and where the background shows in one view only.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/render/morph/cross_dissolve.h"
#include "rayset/render/morph/feature_morph.h"
#include "rayset/render/morph/layer_morph.h"
#include "rayset/render/morph/morph_synthetic_scene.h"

namespace rayset::cli {
namespace {

struct MorphEvalArgs {
  std::string output = "morph-eval";
  double t = 0.5;
  double gain = 4;
};

void RunMorphEval(const MorphEvalArgs& args) {
  CheckMorphT(args.t);
  CheckInput(args.gain > 0, "--gain {} must be positive", args.gain);
  PrepareOutputDir(args.output);
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  WriteImage(JoinPath(args.output, "a.png"), scene.a);
  WriteImage(JoinPath(args.output, "b.png"), scene.b);
  std::ofstream(JoinPath(args.output, "regions.json"))
      << MorphRegionsToJson(scene.regions).dump(1) << "\n";
  const ImageU8 truth = scene.RenderAt(args.t);
  const ImageU8 one_view = scene.OneViewOnlyMask(args.t);
  WriteImage(JoinPath(args.output, "truth.png"), truth);
  WriteImage(JoinPath(args.output, "one_view_only.png"), one_view);

  const LayerMorph layer(scene.a, scene.b, scene.regions);
  WriteImage(JoinPath(args.output, "a_background_recovered.png"),
             U8FromUnitFloat(layer.layered().a.layers.back()));
  const std::pair<const char*, ImageU8> results[] = {
      {"layer", layer.Render(args.t)},
      {"feature", FeatureMorph(scene.a, scene.b, scene.regions, args.t)},
      {"dissolve", CrossDissolve(scene.a, scene.b, args.t)}};
  std::printf("morph at t = %g against the true view (%dx%d), PSNR in dB\n", args.t, truth.width(),
              truth.height());
  std::printf("%-9s %8s %16s\n", "method", "all", "one view only");
  for (const auto& [name, image] : results) {
    WriteImage(JoinPath(args.output, fmt::format("{}.png", name)), image);
    WriteImage(JoinPath(args.output, fmt::format("{}_diff.png", name)),
               AbsoluteDifference(image, truth, args.gain));
    std::printf("%-9s %8.2f %16.2f\n", name, MaskedPsnrDb(image, truth),
                MaskedPsnrDb(image, truth, &one_view));
  }
  std::printf("images in %s (differences x%g)\n", args.output.c_str(), args.gain);
}

}  // namespace

void AddMorphEval(CLI::App& app) {
  auto args = std::make_shared<MorphEvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "morph-eval", "Morphing against truth on a built-in two-view scene with a visibility change");
  cmd->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  cmd->add_option("--t", args->t, "In-between parameter in [0, 1]")->capture_default_str();
  cmd->add_option("--gain", args->gain, "Scale of the difference images")->capture_default_str();
  cmd->callback([args] { RunMorphEval(*args); });
}

}  // namespace rayset::cli
