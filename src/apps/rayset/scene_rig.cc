// rayset scene rig: a synthetic dynamic rig (section 6.5) with its truth: one video or image
// sequence per camera of a moving scene, checkerboard images, audio tracks, RIG.json and the
// true offsets, rotations, intrinsics and distortion.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/scene/rig_dataset.h"
#include "rayset/scene/scene_loader.h"
#include "rayset/scene/synthetic_rig.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;

struct RigArgs {
  std::string scene = "moving";
  std::string output_dir;
  std::string mesh_up = "y";
  std::string grid = "3x3";
  std::string spacing = "0.1";
  std::string size = "320x240";
  double focal_px = 0;
  double k1 = scene::kAppendixBK1;
  double k2 = scene::kAppendixBK2;
  double fps = 30;
  int frames = 30;
  std::string interlace = "none";
  std::string offsets;
  double max_offset_s = 0.3;
  double max_rotation_deg = 2;
  std::uint64_t seed = 1;
  int boards = 12;
  std::string board = "8x5";
  double square_m = 0.03;
  std::string format = "png";
  bool no_audio = false;
  double distance_m = 0;
  int supersampling = 2;
  bool no_shadows = false;
  int threads = 0;
};

// "0.1" (both) or "0.12,0.1" (columns, rows), in metres.
std::array<double, 2> ParseSpacing(const std::string& text) {
  double a = 0, b = 0;
  char comma = 0, rest = 0;
  const int n = std::sscanf(text.c_str(), "%lf%c%lf%c", &a, &comma, &b, &rest);
  if (n == 1) b = a;
  CheckInput((n == 1 || (n == 3 && comma == ',')) && std::isfinite(a) && std::isfinite(b) &&
                 a > 0 && b > 0,
             "--spacing '{}' must be one positive number or two separated by a comma (metres)",
             text);
  return {a, b};
}

// "0.1,-0.05,…": seconds, one per camera in grid order.
std::vector<double> ParseOffsets(const std::string& text) {
  std::vector<double> offsets;
  if (text.empty()) return offsets;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    CheckInput(!item.empty() && end != nullptr && *end == '\0' && std::isfinite(value),
               "--offsets '{}': '{}' is not a number of seconds", text, item);
    offsets.push_back(value);
  }
  return offsets;
}

scene::Interlacing ParseInterlace(const std::string& text) {
  if (text == "top-first") return scene::Interlacing::kTopFirst;
  if (text == "bottom-first") return scene::Interlacing::kBottomFirst;
  return scene::Interlacing::kNone;
}

void RunRig(const RigArgs& args) {
  std::vector<std::string> inputs;
  if (args.scene != "default" && args.scene != "moving") inputs.push_back(args.scene);
  CheckInput(std::isfinite(args.distance_m) && args.distance_m >= 0,
             "--distance {} must be >= 0 (0: the scene's suggestion)", args.distance_m);
  const auto [cols, rows] = ParseGrid(args.grid, "--grid");
  const auto [width, height] = ParseSize(args.size, "--size");
  CheckInput(cols <= 16 && rows <= 16, "--grid {} must be at most 16x16", args.grid);
  CheckInput(width <= 4096 && height <= 4096, "--size {} must be at most 4096x4096", args.size);
  const auto [board_cols, board_rows] = ParseGrid(args.board, "--board");
  const auto [spacing_x, spacing_y] = ParseSpacing(args.spacing);

  scene::SyntheticRigOptions options;
  options.cols = cols;
  options.rows = rows;
  options.spacing_x_m = spacing_x;
  options.spacing_y_m = spacing_y;
  options.width = width;
  options.height = height;
  options.fx = options.fy = args.focal_px;
  options.k1 = args.k1;
  options.k2 = args.k2;
  options.fps = args.fps;
  options.frames = args.frames;
  options.interlacing = ParseInterlace(args.interlace);
  options.offsets_s = ParseOffsets(args.offsets);
  options.max_offset_s = args.max_offset_s;
  options.max_rotation_deg = args.max_rotation_deg;
  options.seed = args.seed;
  scene::RigDatasetOptions dataset;
  dataset.shading.shadows = !args.no_shadows;
  dataset.shading.background = Vec3(0.03, 0.03, 0.05);
  dataset.supersampling = args.supersampling;
  dataset.mp4 = args.format == "mp4";
  dataset.audio = !args.no_audio;
  dataset.boards = args.boards;
  dataset.board.inner_cols = board_cols;
  dataset.board.inner_rows = board_rows;
  dataset.board.square_m = args.square_m;
  dataset.seed = args.seed;
  dataset.board.Check();

  // Never write over an earlier rig: the folder must be new or empty.
  std::error_code error;
  CheckInput(!fs::exists(args.output_dir, error) ||
                 (fs::is_directory(args.output_dir, error) && fs::is_empty(args.output_dir, error)),
             "{}: exists and is not an empty folder; give a new folder for the rig",
             args.output_dir);
  options.Check();
  SetNumThreads(args.threads);
  scene::SceneSetup setup = scene::LoadScene(args.scene, args.mesh_up[0]);
  options.target = setup.view_target;
  options.distance_m = args.distance_m > 0 ? args.distance_m : setup.view_distance_m;
  const scene::SyntheticRig rig = scene::MakeSyntheticRig(options);
  if (!setup.scene.has_motion())
    std::fprintf(stderr,
                 "rayset: note: nothing in the %s moves; the rig's videos are still pictures\n",
                 setup.description.c_str());
  PrepareOutputDir(args.output_dir, inputs);
  for (const std::string& folder : scene::RigDatasetFolders(rig, dataset, args.output_dir))
    PrepareOutputDir(folder, inputs);
  const scene::RigDatasetSummary summary =
      scene::WriteRigDataset(&setup.scene, setup.description, rig, dataset, args.output_dir);
  std::printf(
      "%s: %dx%d rig of the %s: %d frames at %g fps per camera (%dx%d %s%s), offsets %.3f to "
      "%.3f s, turns up to %.2f deg, %d checkerboard images%s; RIG.json, truth in "
      "rig_truth.json\n",
      args.output_dir.c_str(), cols, rows, setup.description.c_str(), args.frames, args.fps, width,
      height, dataset.mp4 ? "MP4" : "PNG",
      options.interlacing == scene::Interlacing::kNone ? "" : ", interlaced", summary.min_offset_s,
      summary.max_offset_s, summary.max_turn_deg, summary.boards,
      args.no_audio ? "" : ", a WAV per camera");
}

}  // namespace

void AddSceneRig(CLI::App& scene) {
  auto args = std::make_shared<RigArgs>();
  CLI::App* cmd = scene.add_subcommand(
      "rig",
      "Render a synthetic dynamic rig of a moving scene: a video (or image sequence) per camera "
      "with known time offsets, small turns, Appendix B distortion and optional interlacing; "
      "checkerboard images, a WAV of clicks per camera, DIR/RIG.json and the truth in "
      "DIR/rig_truth.json");
  cmd->add_option("SCENE", args->scene,
                  "'moving' (the built-in scene with moving objects), 'default', a mesh or a "
                  ".json (with \"motion\" keys)")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output_dir, "Output folder (new or empty)")->required();
  cmd->add_option("--grid", args->grid, "Cameras COLSxROWS")
      ->check(GridValidator("--grid"))
      ->capture_default_str();
  cmd->add_option("--spacing", args->spacing,
                  "Metres between adjacent columns and rows: S, or SX,SY")
      ->capture_default_str();
  cmd->add_option("--size", args->size, "Image size WxH in pixels")
      ->check(SizeValidator("--size"))
      ->capture_default_str();
  cmd->add_option("--focal", args->focal_px,
                  "Focal length in pixels (0: Appendix B's camcorder, scaled to the size)")
      ->capture_default_str();
  cmd->add_option("--k1", args->k1, "Radial distortion k1 (Zhang; Appendix B's)")
      ->capture_default_str();
  cmd->add_option("--k2", args->k2, "Radial distortion k2 (Zhang; Appendix B's)")
      ->capture_default_str();
  cmd->add_option("--fps", args->fps, "Frames per second")->capture_default_str();
  cmd->add_option("--frames", args->frames, "Frames per camera")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--interlace", args->interlace,
                  "Interlaced fields, the first taken half a frame before the second")
      ->check(CLI::IsMember({"none", "top-first", "bottom-first"}))
      ->capture_default_str();
  cmd->add_option("--offsets", args->offsets,
                  "Start offsets in seconds, one per camera in grid order (row by row), "
                  "averaging 0 (default: random within --max-offset)");
  cmd->add_option("--max-offset", args->max_offset_s,
                  "Random offsets are drawn from +-this many seconds, then shifted to average 0")
      ->capture_default_str();
  cmd->add_option("--max-rotation", args->max_rotation_deg,
                  "Each camera is turned about a random axis by up to this many degrees")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the offsets, turns, boards and audio")
      ->capture_default_str();
  cmd->add_option("--boards", args->boards, "Checkerboard images for calibration (0: none)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--board", args->board, "Inner corners of the checkerboard COLSxROWS")
      ->check(GridValidator("--board"))
      ->capture_default_str();
  cmd->add_option("--square", args->square_m, "Side of a checkerboard square (m)")
      ->capture_default_str();
  cmd->add_option("--format", args->format, "Videos as PNG image sequences or MP4 files")
      ->check(CLI::IsMember({"png", "mp4"}))
      ->capture_default_str();
  cmd->add_flag("--no-audio", args->no_audio, "Write no audio tracks");
  cmd->add_option("--distance", args->distance_m,
                  "Distance of the grid in front of the scene's view target (m; 0: the scene's "
                  "suggestion)")
      ->capture_default_str();
  cmd->add_option("--supersampling", args->supersampling,
                  "Colour of a pixel: the mean of NxN rays over it")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_flag("--no-shadows", args->no_shadows, "Do not trace shadow rays");
  AddMeshUpOption(cmd, &args->mesh_up);
  AddThreadsOption(cmd, &args->threads);
  cmd->callback([args] { RunRig(*args); });
}

}  // namespace rayset::cli
