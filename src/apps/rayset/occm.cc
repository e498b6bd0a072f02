// rayset occm: object centred concentric mosaics (4.1): build one from a mesh or a scene, render
// it for given cameras or along a turn-around orbit.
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
#include "rayset/core/io/transforms.h"
#include "rayset/core/io/video_io.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/occm/occm_build.h"
#include "rayset/occm/occm_orbit.h"
#include "rayset/raysets/occm_file.h"
#include "rayset/render/occm_renderer.h"
#include "rayset/scene/scene_loader.h"
#include "rayset/scene/scene_objects.h"

namespace rayset::cli {
namespace {

struct BuildArgs {
  std::string scene;
  std::string output;
  std::string object;
  std::string mesh_up = "y";
  int mosaics = 0;
  int angles = 0;
  int rows = 0;
  int resolution = 336;
  int depth_bits = 8;
  int coverage_rays = 4;
  bool allow_open = false;
  bool from_parallel_images = false;
  int threads = 0;
};

struct RenderArgs {
  std::string occm;
  std::string cameras;
  std::string path;
  std::string output_dir;
  int frames = 90;
  std::string size = "640x480";
  double distance_radii = 3;
  double height_fraction = 0.3;
  double fps = 30;
  int threads = 0;
};

// Renders `cameras` and writes DIR/frame_0000.png … and, when `video_name` is non-empty,
// DIR/video_name (MP4, `fps` frames a second). Returns the paths of the PNG frames.
std::vector<std::string> WriteOccmVideo(const raysets::Occm& occm,
                                        const std::vector<PinholeCamera>& cameras,
                                        const std::string& dir, const std::string& video_name,
                                        double fps) {
  render::OccmRenderer renderer(occm);
  std::vector<std::string> paths;
  std::vector<ImageU8> frames;
  render::OccmView view;
  for (std::size_t f = 0; f < cameras.size(); ++f) {
    renderer.Render(cameras[f], &view);
    paths.push_back(JoinPath(dir, fmt::format("frame_{:04d}.png", f)));
    WriteImage(paths.back(), view.color);
    if (!video_name.empty()) frames.push_back(view.color.Clone());
  }
  if (!video_name.empty()) WriteMp4(JoinPath(dir, video_name), frames, fps);
  return paths;
}

void RunBuild(const BuildArgs& args) {
  SetNumThreads(args.threads);
  const std::vector<std::string> inputs = {args.scene};
  CheckNotAnInput(args.output, inputs);
  const scene::SceneSetup setup = scene::LoadScene(args.scene, args.mesh_up[0]);
  const int object = scene::FindObject(setup.scene, args.object);
  const int open_edges = scene::CountBoundaryEdges(
      scene::ObjectMesh(setup.scene, object, "an OCCM is built around a mesh object"));
  CheckInput(open_edges == 0 || args.allow_open,
             "{}: the mesh '{}' is open ({} boundary edges): rays through its holes see its "
             "inside; pass --allow-open to build anyway",
             args.scene, setup.scene.objects()[object].name, open_edges);

  occm::OccmBuildOptions options;
  options.sampling.mosaics = args.mosaics;
  options.sampling.angles = args.angles;
  options.sampling.rows = args.rows;
  options.sampling.resolution = args.resolution;
  options.depth_bits = args.depth_bits;
  options.coverage_rays = args.coverage_rays;
  options.shading.background = Vec3::Zero();
  options.progress_label = "occm build";
  const raysets::OccmRayset rayset = occm::OccmRaysetForObject(setup.scene, object, options);
  const raysets::Occm occm =
      args.from_parallel_images
          ? occm::BuildOccmFromDepthParallelImages(setup.scene, rayset, options)
          : occm::BuildOccmFromScene(setup.scene, rayset, options);
  raysets::WriteOccm(args.output, occm);
  const raysets::OccmSize& size = rayset.size();
  std::printf(
      "%s: %d mosaics x %d angles x %d rows, cylinder radius %.4g m height %.4g m, %d-bit "
      "depth, of %s ('%s')%s\n",
      args.output.c_str(), size.mosaics, size.angles, size.rows, rayset.cylinder().radius_m,
      rayset.cylinder().height_m, args.depth_bits, setup.description.c_str(),
      setup.scene.objects()[object].name.c_str(),
      open_edges > 0 ? fmt::format(", open mesh ({} boundary edges)", open_edges).c_str() : "");
}

void RunRender(const RenderArgs& args) {
  SetNumThreads(args.threads);
  CheckInput(args.cameras.empty() != args.path.empty(),
             "give either --cameras CAMS.json or --path orbit");
  std::vector<std::string> inputs = {args.occm};
  CameraSet cameras;
  if (!args.cameras.empty()) {
    cameras = ReadTransforms(args.cameras);
    CheckInput(!cameras.frames.empty(), "{}: no frames", args.cameras);
    for (const std::string& file : CameraSetFiles(args.cameras, cameras)) inputs.push_back(file);
  }
  const raysets::Occm occm = raysets::ReadOccm(args.occm);

  if (!args.path.empty()) {
    occm::OrbitOptions orbit;
    orbit.frames = args.frames;
    const auto [width, height] = ParseSize(args.size, "--size");
    orbit.width_px = width;
    orbit.height_px = height;
    orbit.distance_radii = args.distance_radii;
    orbit.height_fraction = args.height_fraction;
    const std::vector<PinholeCamera> orbit_cameras =
        occm::OrbitCameras(occm.rayset().cylinder(), orbit);
    PrepareOutputDir(args.output_dir, inputs);
    CheckNotAnInput(JoinPath(args.output_dir, "orbit.mp4"), inputs);
    for (int f = 0; f < args.frames; ++f)
      CheckNotAnInput(JoinPath(args.output_dir, fmt::format("frame_{:04d}.png", f)), inputs);
    const std::vector<std::string> frames =
        WriteOccmVideo(occm, orbit_cameras, args.output_dir, "orbit.mp4", args.fps);
    std::printf("%s: %zu orbit frames (frame_0000.png ...) and orbit.mp4\n",
                args.output_dir.c_str(), frames.size());
    return;
  }

  PrepareOutputDir(args.output_dir, inputs);
  render::OccmRenderer renderer(occm);
  render::OccmView view;
  std::vector<std::string> refused;
  Progress progress("occm render", std::int64_t(cameras.frames.size()));
  for (std::size_t f = 0; f < cameras.frames.size(); ++f) {
    const PinholeCamera& camera = cameras.frames[f].camera;
    const std::string problem =
        render::OccmViewpointProblem(occm.rayset().cylinder(), camera.center());
    if (!problem.empty()) {
      refused.push_back(fmt::format("frame {}: {}", f, problem));
      continue;
    }
    const std::string png = JoinPath(args.output_dir, fmt::format("{:04d}.png", f));
    const std::string mask = JoinPath(args.output_dir, fmt::format("{:04d}_mask.png", f));
    CheckNotAnInput(png, inputs);
    CheckNotAnInput(mask, inputs);
    renderer.Render(camera, &view);
    WriteImage(png, view.color);
    WriteImage(mask, view.mask);
    progress.Advance();
  }
  // Not CheckInput: it would evaluate refused.front() when nothing was refused.
  if (!refused.empty())
    throw InputError(fmt::format("{}: {} of {} frames not rendered ({}{}); the others are in {}",
                                 args.cameras, refused.size(), cameras.frames.size(),
                                 refused.front(), refused.size() > 1 ? ", ..." : "",
                                 args.output_dir));
  std::printf("%s: %zu views (NNNN.png colour, NNNN_mask.png object mask)\n",
              args.output_dir.c_str(), cameras.frames.size());
}

}  // namespace

void AddOccm(CLI::App& app) {
  CLI::App* occm = app.add_subcommand(
      "occm", "Object centred concentric mosaics (4.1): build from a mesh or scene, render");
  occm->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  CLI::App* build_cmd = occm->add_subcommand(
      "build", "Sample an object's OCCM by ray tracing and write it as an .occm file");
  build_cmd
      ->add_option("SCENE", build->scene, "A mesh (.ply, .obj, ...), a .json scene or 'default'")
      ->required();
  build_cmd->add_option("-o,--output", build->output, "The .occm file to write")->required();
  build_cmd->add_option("--object", build->object,
                        "Name or id of the scene's object (default: its only mesh)");
  build_cmd->add_option("--mosaics", build->mosaics, "N, mosaics over [-R, R] (0: derived)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  build_cmd->add_option("--angles", build->angles, "M, angles over 360 degrees (0: about pi N)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  build_cmd->add_option("--rows", build->rows, "V, rows of a mosaic (0: derived)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  build_cmd
      ->add_option("--resolution", build->resolution, "The larger of N and V when neither is given")
      ->capture_default_str();
  build_cmd->add_option("--depth-bits", build->depth_bits, "Depth code width (Eq. 4-2): 8 or 16")
      ->check(CLI::IsMember({8, 16}))
      ->capture_default_str();
  build_cmd
      ->add_option("--coverage-rays", build->coverage_rays,
                   "Silhouette samples' coverage from N x N rays a cell (1: point samples)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  AddMeshUpOption(build_cmd, &build->mesh_up);
  build_cmd->add_flag("--allow-open", build->allow_open, "Build from a mesh with holes");
  build_cmd->add_flag("--from-parallel-images", build->from_parallel_images,
                      "Render depth parallel images and re-index them (4.1.2)");
  AddThreadsOption(build_cmd, &build->threads);
  build_cmd->callback([build] { RunBuild(*build); });

  auto render = std::make_shared<RenderArgs>();
  CLI::App* render_cmd = occm->add_subcommand(
      "render",
      "Render an .occm for the cameras of CAMS.json (DIR/0000.png, 0000_mask.png, ...) or along "
      "an orbit (--path orbit: DIR/frame_0000.png ... and DIR/orbit.mp4)");
  render_cmd->add_option("OCCM", render->occm, "The .occm file")->required();
  render_cmd->add_option("--cameras", render->cameras, "Cameras (transforms.json)");
  render_cmd->add_option("--path", render->path, "A camera path instead of --cameras")
      ->check(CLI::IsMember({"orbit"}));
  render_cmd->add_option("-o,--output", render->output_dir, "Output folder")->required();
  AddFramesOption(render_cmd, &render->frames, "Orbit: number of frames");
  render_cmd->add_option("--size", render->size, "Orbit: image size")
      ->check(SizeValidator("--size"))
      ->capture_default_str();
  render_cmd
      ->add_option("--distance", render->distance_radii,
                   "Orbit: distance from the axis in cylinder radii (> 1)")
      ->capture_default_str();
  render_cmd
      ->add_option("--height", render->height_fraction,
                   "Orbit: height above mid-height in half heights (within +-1)")
      ->capture_default_str();
  AddFpsOption(render_cmd, &render->fps, "Orbit: video frame rate");
  AddThreadsOption(render_cmd, &render->threads);
  render_cmd->callback([render] { RunRender(*render); });
}

}  // namespace rayset::cli
