// rayset stereo-eval: scores a disparity map against ground truth (Table 5-1, Middlebury).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/stereo/metrics.h"

namespace rayset::cli {
namespace {

struct StereoEvalArgs {
  std::string disparity, ground_truth, output_dir, reliability;
  double gt_scale = 1;
  int min_x = 0;
};

// Ground truth in pixels: a PFM as stored, or a PNG (8 or 16 bit) divided by the scale.
ImageF ReadGroundTruth(const std::string& path, double scale) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".pfm" || ext == ".PFM") {
    ImageF gt = ReadPfm(path);
    CheckInput(gt.channels() == 1, "{}: ground truth must have one channel", path);
    for (int y = 0; y < gt.height(); ++y)
      for (int x = 0; x < gt.width(); ++x) gt.at(x, y) = float(gt.at(x, y) / scale);
    return gt;
  }
  const ImageU16 raw = ReadImageU16(path);
  ImageF gt(raw.width(), raw.height(), 1);
  for (int y = 0; y < gt.height(); ++y)
    for (int x = 0; x < gt.width(); ++x) gt.at(x, y) = float(raw.at(x, y) / scale);
  return gt;
}

void RunStereoEval(const StereoEvalArgs& args) {
  CheckInput(args.gt_scale > 0, "--gt-scale {} must be positive", args.gt_scale);
  const ImageF disparity = ReadPfm(args.disparity);
  CheckInput(disparity.channels() == 1, "{}: disparity map must have one channel", args.disparity);
  const ImageF gt = ReadGroundTruth(args.ground_truth, args.gt_scale);
  CheckInput(gt.width() == disparity.width() && gt.height() == disparity.height(),
             "{} is {}x{} but the disparity map {} is {}x{}", args.ground_truth, gt.width(),
             gt.height(), args.disparity, disparity.width(), disparity.height());
  CheckInput(args.min_x >= 0 && args.min_x < disparity.width(), "--min-x {} must lie in [0, {})",
             args.min_x, disparity.width());
  ImageF reliability;
  if (!args.reliability.empty()) {
    reliability = ReadPfm(args.reliability);
    CheckInput(reliability.width() == disparity.width() &&
                   reliability.height() == disparity.height() && reliability.channels() == 1,
               "{} must be a one-channel {}x{} map", args.reliability, disparity.width(),
               disparity.height());
  }

  const std::vector<std::string> inputs = {args.disparity, args.ground_truth, args.reliability};
  if (!args.output_dir.empty()) PrepareOutputDir(args.output_dir, inputs);

  const stereo::DisparityMetrics m = stereo::EvaluateDisparity(disparity, gt, args.min_x);
  CheckInput(m.known > 0, "{} has no known pixel in the region x >= {}", args.ground_truth,
             args.min_x);
  std::printf("known pixels: %lld (x >= %d)\n", static_cast<long long>(m.known), args.min_x);
  std::printf("density: %.2f%%\n", 100 * m.density());
  std::printf("error: %.2f%% (|d - gt| > 1 among given pixels)\n", 100 * m.error());
  std::printf("bad-1: %.2f%% (over all known pixels)\n", 100 * m.bad1_rate());
  std::printf("bad-2: %.2f%%\n", 100 * m.bad2_rate());

  if (args.output_dir.empty()) return;
  float lo = INFINITY, hi = -INFINITY;
  for (int y = 0; y < gt.height(); ++y)
    for (int x = 0; x < gt.width(); ++x)
      if (gt.at(x, y) > 0 && std::isfinite(gt.at(x, y))) {
        lo = std::min(lo, gt.at(x, y));
        hi = std::max(hi, gt.at(x, y));
      }
  const std::string disparity_png = JoinPath(args.output_dir, "disparity.png");
  const std::string bad_png = JoinPath(args.output_dir, "bad_pixels.png");
  CheckNotAnInput(disparity_png, inputs);
  CheckNotAnInput(bad_png, inputs);
  WriteImage(disparity_png, stereo::ColorizeDisparity(disparity, lo, hi));
  WriteImage(bad_png, stereo::BadPixelImage(disparity, gt));
  if (!reliability.empty()) {
    const std::string reliability_png = JoinPath(args.output_dir, "reliability.png");
    CheckNotAnInput(reliability_png, inputs);
    WriteImage(reliability_png, stereo::ColorizeReliability(reliability, 20));
  }
  std::printf("images: %s\n", args.output_dir.c_str());
}

}  // namespace

void AddStereoEval(CLI::App& app) {
  auto args = std::make_shared<StereoEvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stereo-eval", "Density, error, bad-1 and bad-2 of a disparity map against ground truth");
  cmd->add_option("DISP", args->disparity, "Disparity map (PFM, +inf where no value)")->required();
  cmd->add_option("GT", args->ground_truth,
                  "Ground truth (PFM, or PNG as Middlebury stores it; 0 = unknown)")
      ->required();
  cmd->add_option("--gt-scale", args->gt_scale, "Ground-truth values per pixel of disparity")
      ->capture_default_str();
  cmd->add_option("--min-x", args->min_x,
                  "Evaluate pixels with x >= this only (the largest disparity searched)")
      ->capture_default_str();
  cmd->add_option("--reliability", args->reliability, "Reliability map to draw (PFM)");
  cmd->add_option("-o,--output", args->output_dir,
                  "Folder for disparity.png, bad_pixels.png (and reliability.png)");
  cmd->callback([args] { RunStereoEval(*args); });
}

}  // namespace rayset::cli
