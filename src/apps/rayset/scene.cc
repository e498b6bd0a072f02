// rayset scene: ground truth by ray tracing (scene/): render given cameras, or make a camera
// field (section 6.1) with its depth and disparity maps and held-out views.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/scene/camera_rig.h"
#include "rayset/scene/field_dataset.h"
#include "rayset/scene/scene_loader.h"

namespace rayset::cli {
namespace {

struct SceneArgs {
  std::string scene = "default";
  std::string output_dir;
  std::string mesh_up = "y";
  bool as_is = false;
  bool no_shadows = false;
  // Rays per pixel along each axis, box-filtered: a camera integrates over its pixels, and one
  // ray per pixel aliases fine textures differently in every view.
  int supersampling = 3;
  int threads = 0;
};

struct RenderArgs : SceneArgs {
  std::string cameras;
  // Scene time (s) of frames that give no `time` of their own.
  double time_s = 0;
};

struct FieldArgs : SceneArgs {
  std::string grid = "4x4";
  std::string size = "320x240";
  double spacing_m = 0.1;
  double focal_px = 280;
  double distance_m = 0;
  double radius_m = 0;
  bool cylinder = false;
  bool outward = false;
};

scene::SceneSetup LoadSceneArg(const SceneArgs& args) {
  SetNumThreads(args.threads);
  return scene::LoadScene(args.scene, args.mesh_up[0],
                          args.as_is ? scene::MeshStaging::kAsIs : scene::MeshStaging::kOnFloor);
}

std::vector<std::string> InputsOf(const SceneArgs& args) {
  std::vector<std::string> inputs;
  if (args.scene != "default" && args.scene != "moving" && !args.scene.empty())
    inputs.push_back(args.scene);
  return inputs;
}

scene::ViewRenderOptions ViewOptions(const SceneArgs& args) {
  scene::ViewRenderOptions options;
  options.shading.shadows = !args.no_shadows;
  options.shading.background = Vec3(0.03, 0.03, 0.05);
  options.supersampling = args.supersampling;
  return options;
}

void RunRender(const RenderArgs& args) {
  const CameraSet cameras = ReadTransforms(args.cameras);
  CheckInput(!cameras.frames.empty(), "{}: no frames", args.cameras);
  CheckInput(std::isfinite(args.time_s), "--time {} must be finite", args.time_s);
  scene::SceneSetup setup = LoadSceneArg(args);
  // The images the cameras' file names are inputs too: rendering into their folder must not
  // replace them.
  std::vector<std::string> inputs = InputsOf(args);
  for (const std::string& file : CameraSetFiles(args.cameras, cameras)) inputs.push_back(file);
  PrepareOutputDir(args.output_dir, inputs);
  const scene::ViewRenderOptions options = ViewOptions(args);
  Progress progress("scene render", std::int64_t(cameras.frames.size()));
  for (std::size_t i = 0; i < cameras.frames.size(); ++i) {
    if (setup.scene.has_motion())
      setup.scene.SetTime(cameras.frames[i].time_s.value_or(args.time_s));
    const std::string png = JoinPath(args.output_dir, fmt::format("{:04d}.png", i));
    const std::string depth = JoinPath(args.output_dir, fmt::format("{:04d}_depth.pfm", i));
    CheckNotAnInput(png, inputs);
    CheckNotAnInput(depth, inputs);
    scene::WriteView(setup.scene, cameras.frames[i].camera, options, png, depth);
    progress.Advance();
  }
  std::printf("%s: %zu views of the %s (colour PNG, z-depth PFM)\n", args.output_dir.c_str(),
              cameras.frames.size(), setup.description.c_str());
}

void RunField(const FieldArgs& args) {
  const std::vector<std::string> inputs = InputsOf(args);
  const auto [cols, rows] = ParseGrid(args.grid, "--grid");
  const auto [width, height] = ParseSize(args.size, "--size");
  CheckInput(!(args.outward && !args.cylinder), "--outward needs --cylinder");
  PrepareOutputDir(args.output_dir, inputs);
  const scene::SceneSetup setup = LoadSceneArg(args);

  scene::CameraRigOptions options;
  options.surface = args.cylinder ? scene::CameraRigOptions::Surface::kCylinder
                                  : scene::CameraRigOptions::Surface::kPlane;
  options.inward = !args.outward;
  options.radius_m = args.radius_m;
  options.cols = cols;
  options.rows = rows;
  options.spacing_m = args.spacing_m;
  options.width = width;
  options.height = height;
  options.focal_px = args.focal_px;
  options.target = setup.view_target;
  options.distance_m = args.distance_m > 0 ? args.distance_m : setup.view_distance_m;
  const scene::CameraRig rig = scene::MakeCameraRig(options);
  for (const std::string& file : scene::FieldDatasetFiles(rig, args.output_dir))
    CheckNotAnInput(file, inputs);
  const std::string heldout_dir = JoinPath(args.output_dir, "heldout");
  if (!rig.heldout.empty()) PrepareOutputDir(heldout_dir, inputs);
  scene::WriteFieldDataset(setup.scene, rig, ViewOptions(args), args.output_dir);
  std::printf(
      "%s: %dx%d %s camera field of the %s (baseline %.4g m, f %.4g px), %zu held-out "
      "views in %s\n",
      args.output_dir.c_str(), cols, rows, args.cylinder ? "cylindrical" : "planar",
      setup.description.c_str(), rig.baseline_m, args.focal_px, rig.heldout.size(),
      heldout_dir.c_str());
}

void AddSceneOptions(CLI::App* cmd, SceneArgs* args) {
  cmd->add_option("-o,--output", args->output_dir, "Output folder")->required();
  CLI::Option* mesh_up = AddMeshUpOption(cmd, &args->mesh_up);
  cmd->add_flag("--as-is", args->as_is,
                "Show a mesh file where it is, in its own coordinates: no floor, no wall, no "
                "rescaling (by default it stands on a floor, 1 m tall)")
      ->excludes(mesh_up);
  cmd->add_flag("--no-shadows", args->no_shadows, "Do not trace shadow rays");
  cmd->add_option("--supersampling", args->supersampling,
                  "Colour of a pixel: the mean of NxN rays over it (1: one ray through its "
                  "centre); depth and masks come from the centre ray")
      ->check(CLI::Range(1, scene::kMaxSupersampling))
      ->capture_default_str();
  AddThreadsOption(cmd, &args->threads);
}

}  // namespace

void AddScene(CLI::App& app) {
  CLI::App* scene = app.add_subcommand(
      "scene", "Ground truth by ray tracing: the built-in scene, a mesh, or a JSON scene");
  scene->require_subcommand(1);

  auto render = std::make_shared<RenderArgs>();
  CLI::App* render_cmd = scene->add_subcommand(
      "render",
      "Render the cameras of CAMS.json: DIR/0000.png (sRGB), DIR/0000_depth.pfm "
      "(z-depth, +inf where nothing is hit), ...");
  render_cmd->add_option("SCENE", render->scene, "'default', a mesh (.ply, .obj, ...) or a .json")
      ->required();
  render_cmd->add_option("--cameras", render->cameras, "Cameras (transforms.json)")->required();
  render_cmd
      ->add_option("--time", render->time_s,
                   "Scene time in seconds for frames without a 'time' key (scenes with motion)")
      ->capture_default_str();
  AddSceneOptions(render_cmd, render.get());
  render_cmd->callback([render] { RunRender(*render); });

  auto field = std::make_shared<FieldArgs>();
  CLI::App* field_cmd = scene->add_subcommand(
      "field",
      "Make a camera field: DIR/transforms.json, views, GT depth and stereo disparity "
      "(d = f_px * baseline / z), and held-out views in DIR/heldout/ (mask_path: the purely "
      "diffuse surfaces)");
  field_cmd->add_option("SCENE", field->scene, "'default', a mesh (.ply, .obj, ...) or a .json")
      ->capture_default_str();
  AddSceneOptions(field_cmd, field.get());
  field_cmd->add_option("--grid", field->grid, "Cameras")
      ->check(GridValidator("--grid"))
      ->capture_default_str();
  field_cmd->add_option("--size", field->size, "Image size in pixels")
      ->check(SizeValidator("--size"))
      ->capture_default_str();
  field_cmd->add_option("--spacing", field->spacing_m, "Distance between neighbours (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  field_cmd->add_option("--focal", field->focal_px, "Focal length (pixels)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  field_cmd
      ->add_option("--distance", field->distance_m,
                   "Distance of the grid in front of the scene's view target (m; 0: the "
                   "scene's suggestion)")
      ->capture_default_str();
  field_cmd->add_flag("--cylinder", field->cylinder, "Cameras on a vertical cylinder (Eq. 6-3)");
  field_cmd->add_flag("--outward,!--inward", field->outward,
                      "Cylinder cameras face away from the axis (--outward) or towards it "
                      "(--inward, the default)");
  field_cmd->add_option("--radius", field->radius_m, "Cylinder radius (m; 0: the distance)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  field_cmd->callback([field] { RunField(*field); });

  AddSceneRig(*scene);
}

}  // namespace rayset::cli
