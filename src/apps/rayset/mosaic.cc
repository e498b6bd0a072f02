// rayset mosaic: concentric mosaics (Shum and He; Eq. 3-11) built from a ray-traced scene and
// rendered by the backward column lookup for viewpoints inside the circle (3.3.1).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/plenoptic_cli.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/progress.h"
#include "rayset/render/concentric_mosaic_renderer.h"
#include "rayset/scene/rayset_sampler.h"
#include "rayset/scene/scene_loader.h"

namespace rayset::cli {
namespace {

struct BuildArgs {
  SceneBuildArgs scene;
  double radius_m = 0.5;
  int radial_samples = 65;
  int angular_samples = 1440;
  int vertical_samples = 240;
  double fov_deg = 50;
};

struct RenderArgs {
  ViewArgs views;
  EditArgs edits;
  double assumed_depth_m = 0;
  bool nearest = false;
};

void RunBuild(const BuildArgs& args) {
  const scene::SceneSetup setup = LoadBuildScene(args.scene);

  // The circles stand in front of the scene (the module's cameras look along +y), a quarter of
  // the view distance short of the cameras' plane, at the view target's height.
  render::ConcentricMosaicLayout layout;
  layout.center = setup.view_target - Vec3(0, 0.75 * setup.view_distance_m, 0);
  layout.radius_m = args.radius_m;
  layout.radial_samples = args.radial_samples;
  layout.angular_samples = args.angular_samples;
  layout.vertical_samples = args.vertical_samples;
  layout.vertical_fov_deg = args.fov_deg;
  const raysets::ConcentricMosaic mosaic = render::MakeConcentricMosaic(layout);
  scene::ShadingOptions shading;
  shading.shadows = !args.scene.no_shadows;
  AttributeStore all = scene::SampleRayset(setup.scene, mosaic, shading, "mosaic build");
  AttributeStore colour(all.num_samples());
  colour.Add(channel::kColor, 3).values = std::move(all.Get(channel::kColor).values);
  raysets::WriteRaysetFile(args.scene.output, mosaic, colour);
  std::printf(
      "%s: concentric mosaics of the %s, radius %.3g m about (%.3g, %.3g, %.3g), %d x %d "
      "x %d samples\n",
      args.scene.output.c_str(), setup.description.c_str(), args.radius_m, layout.center.x(),
      layout.center.y(), layout.center.z(), args.radial_samples, args.angular_samples,
      args.vertical_samples);
}

void RunRender(const RenderArgs& args) {
  // Everything that can be checked before the mosaics are read.
  const Edits edits(args.edits);
  const auto [width, height] = ParseSize(args.views.size, "--size");
  CheckInput(args.assumed_depth_m >= 0, "--assumed-depth {} must be >= 0", args.assumed_depth_m);
  std::vector<std::string> inputs = PrepareViews(args.views);
  const std::string& path = args.views.input;

  raysets::RaysetFile file =
      ReadRaysetFileOf<raysets::ConcentricMosaic>(path, "concentric mosaics");
  const auto* mosaic = static_cast<const raysets::ConcentricMosaic*>(file.rayset.get());
  render::MosaicRenderOptions options;
  options.nearest = args.nearest;
  if (args.assumed_depth_m > 0) options.assumed_depth_m = args.assumed_depth_m;
  options.filter = edits.Apply(*mosaic, &file.attributes);
  const render::ConcentricMosaicRenderer renderer(*mosaic, file.attributes);
  file.attributes = AttributeStore();
  const LatticeAxis& r_axis = mosaic->lattice().axis(0);
  const double radius =
      mosaic->RadiusOf(std::max(std::abs(r_axis.first), std::abs(r_axis.Value(r_axis.count - 1))) +
                       0.5 * std::abs(r_axis.step));

  // The default camera: at the centre, looking along +y, level, with the slit's vertical field
  // of view.
  Intrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  const LatticeAxis& v_axis = mosaic->lattice().axis(2);
  const double half_v = 0.5 * v_axis.count * std::abs(v_axis.step);
  intrinsics.fx = intrinsics.fy = 0.5 * height * mosaic->focal() / half_v;
  intrinsics.cx = 0.5 * width;
  intrinsics.cy = 0.5 * height;
  const std::vector<PinholeCamera> cameras = ReadViewCameras(
      args.views,
      PinholeCamera(intrinsics,
                    LookAt(mosaic->center(), mosaic->center() + Vec3::UnitY(), Vec3::UnitZ())),
      &inputs);

  Progress progress("mosaic render", std::int64_t(cameras.size()));
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const Vec3 offset = cameras[i].center() - mosaic->center();
    const double distance = std::hypot(offset.x(), offset.y());
    CheckInput(distance < radius,
               "camera {} stands {:.3g} m from the mosaics' centre, outside their circle (radius "
               "{:.3g} m)",
               i, distance, radius);
    const render::BackwardRendering image = renderer.Render(cameras[i], options);
    WriteImage(ViewPath(args.views, i, inputs), LinearToSrgb8(image.color));
    progress.Advance();
  }
  std::printf("%s: %zu view%s of %s (%s%s%s)\n", args.views.output_dir.c_str(), cameras.size(),
              cameras.size() == 1 ? "" : "s", path.c_str(),
              options.nearest ? "nearest" : "trilinear", options.filter ? ", filter " : "",
              options.filter ? options.filter->name().c_str() : "");
}

}  // namespace

void AddMosaic(CLI::App& app) {
  CLI::App* mosaic = app.add_subcommand(
      "mosaic", "Concentric mosaics (Shum and He): build from a scene, render inside the circle");
  mosaic->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  CLI::App* build_cmd =
      mosaic->add_subcommand("build", "Sample concentric mosaics from a ray-traced scene");
  AddSceneBuildOptions(build_cmd, &build->scene, "Output file (.cmos)");
  build_cmd->add_option("--radius", build->radius_m, "Radius of the largest circle (m)")
      ->capture_default_str();
  build_cmd
      ->add_option("--radial-samples", build->radial_samples,
                   "Circles across [-R, R], radii R sqrt(k/n)")
      ->capture_default_str();
  build_cmd->add_option("--angular-samples", build->angular_samples, "Columns per turn")
      ->capture_default_str();
  build_cmd->add_option("--vertical-samples", build->vertical_samples, "Pixels per column")
      ->capture_default_str();
  build_cmd->add_option("--fov", build->fov_deg, "Vertical field of view (degrees)")
      ->capture_default_str();
  build_cmd->callback([build] { RunBuild(*build); });

  auto render = std::make_shared<RenderArgs>();
  CLI::App* render_cmd = mosaic->add_subcommand(
      "render", "Render views inside the circle: DIR/0000.png, 0001.png ... one per camera");
  AddViewOptions(render_cmd, &render->views, "Mosaic file (from mosaic build)", "480x360",
                 "at the centre looking +y");
  AddEditOptions(render_cmd, &render->edits);
  render_cmd->add_option("--assumed-depth", render->assumed_depth_m,
                         "Constant-depth correction of the vertical distortion (m; 0: off)");
  render_cmd->add_flag("--nearest", render->nearest, "Nearest sample instead of trilinear");
  render_cmd->callback([render] { RunRender(*render); });
}

}  // namespace rayset::cli
