// rayset demo: the main job on the built-in scene. Every stage is a list of ordinary `rayset`
// command lines, run in this process one after the other, so that what the demo does is what a
// user can type; index.html shows each stage's commands, what they printed, and their pictures.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/app.h"
#include "apps/rayset/cli_util.h"
#include "apps/rayset/html_report.h"
#include "apps/rayset/stdout_capture.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"

namespace rayset::cli {
namespace {
namespace fs = std::filesystem;

struct DemoArgs {
  std::string output_dir = "demo-out";
  bool quick = false;
  int threads = 0;
};

// Pictures of a stage: the PNGs of `folder` (relative to the demo folder) whose names contain
// `contains`, in name order, at most `max_count`.
struct Gallery {
  std::string folder;
  std::string caption;
  std::string contains = ".png";
  int max_count = 16;
  int columns = 4;
  int width_px = 240;
};

struct Stage {
  std::string folder;
  std::string title;
  std::string text;
  std::vector<std::vector<std::string>> commands;
  std::vector<Gallery> galleries;
  std::vector<std::string> videos;
};

// Sizes of the full demo and of --quick (a smoke test of every stage in well under a minute).
struct DemoSizes {
  std::string field_size;
  std::string focal_px;
  std::string spacing_m;
  std::string max_disparity_px;
  std::string slab_uv;
  std::string slab_st;
  std::string path_frames;
  std::string occm_resolution;
  std::string spiral_photos;
  std::string spiral_photo_size;
};

DemoSizes SizesFor(bool quick) {
  if (quick) return {"160x120", "140", "0.2", "15", "6", "48", "8", "48", "12", "64"};
  return {"640x480", "560", "0.08", "31", "16", "192", "48", "336", "80", "256"};
}

std::vector<Stage> MakeStages(const DemoArgs& args) {
  const DemoSizes z = SizesFor(args.quick);
  const std::string d = args.output_dir;
  auto at = [&](const std::string& path) { return JoinPath(d, path); };
  const std::string threads = std::to_string(args.threads);
  std::vector<Stage> stages;

  stages.push_back(
      {"field",
       "Scene and camera field",
       "The built-in scene, ray traced (Embree) as a 4x4 planar camera field: colour, z-depth and "
       "ground-truth disparity per view (the rayset block of transforms.json says where each "
       "camera sits in the grid), and held-out cameras between them for evaluation.",
       {{"scene", "field", "default", "-o", at("field"), "--grid", "4x4", "--size", z.field_size,
         "--focal", z.focal_px, "--spacing", z.spacing_m, "--threads", threads},
        {"info", at("field/transforms.json")}},
       {{"field", "field view", "0.png"},
        {"field", "field view", "1.png"},
        {"field/heldout", "held-out truth", ".png", 9, 3}}});

  stages.push_back(
      {"lightfield",
       "Light slab (3.2.3) and distortion filters (3.4.1)",
       "A light slab of the scene: a uv camera plane times an st focal plane, sampled by ray "
       "tracing into the rayset container, rendered backward (quadrilinear) for a camera facing "
       "its centre, plainly and under each distortion filter of Fig. 3-12.",
       {{"lightfield", "build", "default", "-o", at("lightfield/scene.slab"), "--uv-samples",
         z.slab_uv, "--st-samples", z.slab_st, "--threads", threads},
        {"info", at("lightfield/scene.slab")},
        {"lightfield", "render", at("lightfield/scene.slab"), "-o", at("lightfield/views"),
         "--gallery", "--threads", threads}},
       {{"lightfield/views", "filters (Fig. 3-12)", "gallery", 1, 1, 960},
        {"lightfield/views", "rendered view", "0"}}});

  stages.push_back(
      {"stereo",
       "Reliability-based stereo (chapter 5)",
       "Unambiguous two-view matching of two horizontally adjacent field views, scored against the "
       "ray-traced disparity: density and error as in Table 5-1.",
       {{"stereo", at("field/0000.png"), at("field/0001.png"), "-o", at("stereo/disparity.pfm"),
         "--mode", "unambiguous", "--max-disp", z.max_disparity_px, "--reliability",
         at("stereo/reliability.pfm"), "--threads", threads},
        {"stereo-eval", at("stereo/disparity.pfm"), at("field/0000_disparity.pfm"), "--reliability",
         at("stereo/reliability.pfm"), "-o", at("stereo")}},
       {{"stereo", "stereo", ".png", 4, 4, 320}}});

  stages.push_back(
      {"mvs",
       "Multi-view stereo (5.3.2)",
       "Reliability-based matching of every view of the field against its grid neighbours, with "
       "strong consistency per pair and weak consistency across all views: a disparity map per "
       "view, scored here for view 5 against the ray-traced truth.",
       {{"mvs", at("field/transforms.json"), "-o", at("mvs"), "--max-disp", z.max_disparity_px,
         "--threads", threads},
        {"stereo-eval", at("mvs/0005_disparity.pfm"), at("field/0005_disparity.pfm"), "-o",
         at("mvs/eval")}},
       {{"mvs/eval", "view 5", ".png", 4, 4, 320}}});

  stages.push_back(
      {"render",
       "Camera field rendering (chapter 6)",
       "Held-out in-between views rendered by every method from the field with the multi-view "
       "disparities (each row: truth, then the methods in the order of the table), PSNR and SSIM "
       "against the ray-traced truth, and a fly-through rendered by the combined method.",
       {{"field", "eval", at("mvs/transforms.json"), at("field/heldout/transforms.json"), "-o",
         at("render/eval"), "--threads", threads},
        {"render", at("mvs/transforms.json"), "--path", "orbit", "--frames", z.path_frames, "-o",
         at("render/flythrough"), "--threads", threads}},
       {{"render/eval", "held-out", "view", 9, 1, 1000}},
       {"render/flythrough/path.mp4"}});

  stages.push_back(
      {"occm",
       "Object centred concentric mosaics (4.1)",
       "The bunny of the scene (an open mesh, so built with --allow-open) as an OCCM (colour and "
       "8-bit depth per ray), rendered by backward "
       "column mapping and forward 1D warping in occlusion-compatible order on a turn-around path.",
       {{"occm", "build", "default", "--object", "bunny", "--allow-open", "-o",
         at("occm/bunny.occm"), "--resolution", z.occm_resolution, "--threads", threads},

        {"occm", "render", at("occm/bunny.occm"), "--path", "orbit", "--frames", z.path_frames,
         "--size", z.field_size, "-o", at("occm/orbit"), "--threads", threads}},
       {{"occm/orbit", "turn-around frame", "00", 8}},
       {"occm/orbit/orbit.mp4"}});

  stages.push_back(
      {"spiral",
       "Spiral texture mapping (4.2)",
       "The demo scene's bunny, made glossy, as spiral textures: view-independent layered depth "
       "images on the faces of a box and view-dependent images for every direction of the spiral, "
       "rendered from held-out directions (left) beside the ray-traced truth (middle) and the "
       "view-independent step alone (right), with the PSNR in the log.",
       {{"spiral", "build", "default", "--object", "bunny", "--glossy", "-o",
         at("spiral/bunny.spiral"), "--k", args.quick ? "1/8" : "1/24", "--pixels-per-m",
         args.quick ? "48" : "160", "--photo-count", z.spiral_photos, "--photo-size",
         z.spiral_photo_size, "--threads", threads},
        {"spiral", "info", at("spiral/bunny.spiral")},
        {"spiral", "eval", at("spiral/bunny.spiral"), "default", "--object", "bunny", "--glossy",
         "--views", args.quick ? "2" : "4", "--size", args.quick ? "96" : "320", "-o",
         at("spiral/views"), "--threads", threads}},
       {{"spiral/views", "spiral | truth | view-independent", ".png", 12, 3, 240}}});

  stages.push_back(
      {"morph",
       "Layer-based morphing (4.3)",
       "Two views of a scene with a visibility change; the in-between frame (t = 0.5) by the "
       "layer-based morph, the feature-based morph and the cross-dissolve, against the true "
       "in-between view: first a scene drawn analytically, then a ray-traced one whose regions "
       "are its faces projected into both views and ordered by depth (diff: |morph - truth| x 4; "
       "a_layer: the layer images of A, hidden parts recovered).",
       {{"morph-eval", "-o", at("morph")},
        {"morph-eval", "--scene", "traced", "-o", at("morph/traced"), "--width",
         args.quick ? "160" : "320"}},
       {{"morph", "analytic scene", ".png", 12, 4, 240},
        {"morph/traced", "ray-traced scene", ".png", 16, 4, 240}}});

  return stages;
}

std::vector<std::string> PicturesOf(const std::string& dir, const Gallery& gallery) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(JoinPath(dir, gallery.folder), error)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".png" && name.find(gallery.contains) != std::string::npos)
      names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  if (int(names.size()) > gallery.max_count) names.resize(gallery.max_count);
  return names;
}

std::string CommandText(const std::vector<std::string>& command) {
  std::string text = "rayset";
  for (const std::string& arg : command) text += " " + arg;
  return text;
}

std::string ReadText(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// Runs a stage's commands until one fails; returns the failure, or "" when all succeeded.
std::string RunStage(const Stage& stage, const std::string& dir, const std::string& log_path) {
  PrepareOutputDir(JoinPath(dir, stage.folder));
  for (const std::vector<std::string>& command : stage.commands) {
    std::fprintf(stderr, "demo: %s\n", CommandText(command).c_str());
    int exit_code = 0;
    {
      std::ofstream(log_path, std::ios::app) << "$ " << CommandText(command) << "\n";
      const StdoutCapture capture(log_path);
      exit_code = RunCommandLine(command);
    }
    if (exit_code != 0)
      return fmt::format("'{}' failed (exit code {})", CommandText(command), exit_code);
  }
  return "";
}

void RunDemo(const DemoArgs& args) {
  PrepareOutputDir(args.output_dir);
  HtmlReport report("rayset demo");
  report.Paragraph(
      "Image-based rendering with raysets (M. Gong, 2003) on the built-in ray-traced scene. "
      "Each stage lists the commands it ran (you can run them yourself) and what they printed.");
  std::vector<std::string> failures;
  const auto start = std::chrono::steady_clock::now();
  for (const Stage& stage : MakeStages(args)) {
    const std::string log_path = JoinPath(args.output_dir, stage.folder + "/log.txt");
    std::error_code error;
    fs::remove(log_path, error);
    std::string failure;
    try {
      failure = RunStage(stage, args.output_dir, log_path);
    } catch (const Error& e) {
      failure = e.what();
    }
    report.Section(stage.title, stage.text);
    report.Preformatted(ReadText(log_path));
    if (!failure.empty()) {
      failures.push_back(stage.title + ": " + failure);
      report.Paragraph("This stage failed: " + failure);
    }
    for (const Gallery& gallery : stage.galleries) {
      std::vector<HtmlReport::Figure> figures;
      for (const std::string& name : PicturesOf(args.output_dir, gallery))
        figures.push_back({gallery.folder + "/" + name, gallery.caption + " " + name});
      if (!figures.empty()) report.Images(figures, gallery.columns, gallery.width_px);
    }
    for (const std::string& video : stage.videos)
      if (fs::exists(JoinPath(args.output_dir, video))) report.Video(video, video);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.Paragraph(fmt::format("Ran in {:.1f} s.", seconds));
  const std::string index = JoinPath(args.output_dir, "index.html");
  report.Write(index);
  std::printf("%s: the demo's results (%.1f s)\n", index.c_str(), seconds);
  if (!failures.empty()) {
    std::string summary = fmt::format("{} demo stage(s) failed", failures.size());
    for (const std::string& f : failures) summary += "; " + f;
    throw Error(summary);
  }
}

}  // namespace

void AddDemo(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "The main job on the built-in scene: every stage, and DIR/index.html to look at");
  cmd->add_option("-o,--output", args->output_dir, "Output folder")->capture_default_str();
  cmd->add_flag("--quick", args->quick, "Small sizes: a smoke test of every stage");
  AddThreadsOption(cmd, &args->threads);
  cmd->callback([args] { RunDemo(*args); });
}

}  // namespace rayset::cli
