// rayset morph-eval: the morph evaluation against truth on a built-in two-view scene with a
// visibility change: the analytic scene (morph/morph_synthetic_scene.h) or the ray-traced
// one (morph/traced/morph_traced_scene.h) with its regions made from the known geometry.
// Writes the inputs, the regions, the truth, the three methods, difference images and PSNR, over
// the whole frame and where the truth shows what one reference does not.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/core/io/image_io.h"
#include "rayset/morph/cross_dissolve.h"
#include "rayset/morph/morph_evaluation.h"
#include "rayset/morph/morph_image_metrics.h"
#include "rayset/morph/morph_synthetic_scene.h"
#include "rayset/morph/traced/morph_traced_scene.h"

namespace rayset::cli {
namespace {

struct MorphEvalArgs {
  std::string output = "morph-eval";
  std::string scene = "analytic";
  double t = 0.5;
  double gain = 4;
  int width = 320;
};

// A scene's references, regions, truth at t and mask of what one reference does not show.
struct EvaluationInputs {
  ImageU8 a, b;
  morph::MorphRegions regions;
  ImageU8 truth, one_view_only;
};

EvaluationInputs MakeInputs(const MorphEvalArgs& args) {
  if (args.scene == "analytic") {
    const morph::MorphSyntheticScene scene = morph::MakeSlidingBoxScene();
    return {scene.a, scene.b, scene.regions, scene.RenderAt(args.t), scene.OneViewOnlyMask(args.t)};
  }
  morph::TracedMorphSceneOptions options;
  options.width = args.width;
  options.height = args.width * 3 / 4;
  const morph::MorphTracedScene scene = morph::MakeTracedMorphScene(options);
  return {scene.a, scene.b, scene.regions, scene.RenderAt(args.t), scene.OneViewOnlyMask(args.t)};
}

void RunMorphEval(const MorphEvalArgs& args) {
  morph::CheckMorphT(args.t);
  CheckInput(args.gain > 0, "--gain {} must be positive", args.gain);
  CheckInput(args.scene == "analytic" || args.scene == "traced",
             "--scene {} is not one of analytic, traced", args.scene);
  CheckInput(args.width >= 16, "--width {} must be at least 16", args.width);
  PrepareOutputDir(args.output);
  const EvaluationInputs in = MakeInputs(args);
  WriteImage(JoinPath(args.output, "a.png"), in.a);
  WriteImage(JoinPath(args.output, "b.png"), in.b);
  WriteFileAtomically(JoinPath(args.output, "regions.json"),
                      morph::MorphRegionsToJson(in.regions).dump(1) + "\n");
  WriteImage(JoinPath(args.output, "truth.png"), in.truth);
  WriteImage(JoinPath(args.output, "one_view_only.png"), in.one_view_only);

  const morph::LayerMorph layer(in.a, in.b, in.regions);
  // The layer images of A, hidden parts recovered (from B where it shows them, then the fit).
  const std::vector<ImageF>& layers_of_a = layer.layered().a.layers;
  for (std::size_t n = 0; n < layers_of_a.size(); ++n)
    WriteImage(JoinPath(args.output, fmt::format("a_layer{}.png", n)),
               morph::U8FromUnitFloat(layers_of_a[n]));
  std::string table = fmt::format(
      "morph at t = {} against the true view ({}x{}, {} scene), PSNR in dB\n"
      "{:<9} {:>8} {:>16}\n",
      args.t, in.truth.width(), in.truth.height(), args.scene, "method", "all", "one view only");
  for (const morph::MorphMethodResult& result :
       morph::EvaluateMorphMethods(layer, in.a, in.b, args.t, in.truth, in.one_view_only)) {
    WriteImage(JoinPath(args.output, result.method + ".png"), result.image);
    WriteImage(JoinPath(args.output, result.method + "_diff.png"),
               morph::AbsoluteDifference(result.image, in.truth, args.gain));
    table += fmt::format("{:<9} {:>8.2f} {:>16.2f}\n", result.method, result.psnr_db,
                         result.psnr_one_view_only_db);
  }
  WriteFileAtomically(JoinPath(args.output, "psnr.txt"), table);
  std::printf("%simages in %s (differences x%g)\n", table.c_str(), args.output.c_str(), args.gain);
}

}  // namespace

void AddMorphEval(CLI::App& app) {
  auto args = std::make_shared<MorphEvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "morph-eval", "Morphing against truth on a built-in two-view scene with a visibility change");
  cmd->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  cmd->add_option("--scene", args->scene,
                  "analytic (drawn exactly) or traced (ray traced, regions from its geometry)")
      ->capture_default_str();
  cmd->add_option("--t", args->t, "In-between parameter in [0, 1]")->capture_default_str();
  cmd->add_option("--gain", args->gain, "Scale of the difference images")->capture_default_str();
  cmd->add_option("--width", args->width, "Width of the traced scene's images (height 3/4 of it)")
      ->capture_default_str();
  cmd->callback([args] { RunMorphEval(*args); });
}

}  // namespace rayset::cli
