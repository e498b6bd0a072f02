// rayset lightfield: light slabs (3.2.3, 3.3.1) built from a ray-traced scene and rendered
// backward, with the distortion and re-shading filters of 3.4.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/plenoptic_cli.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/progress.h"
#include "rayset/edit/image_warp.h"
#include "rayset/raysets/perspective.h"
#include "rayset/render/filter_gallery.h"
#include "rayset/render/light_slab_layout.h"
#include "rayset/render/light_slab_renderer.h"
#include "rayset/scene/rayset_sampler.h"
#include "rayset/scene/scene_loader.h"

namespace rayset::cli {
namespace {

struct BuildArgs {
  SceneBuildArgs scene;
  int uv_samples = 16;
  int st_samples = 128;
  double uv_size_m = 0.5;
  double st_size_m = 3;
  double distance_m = 0;
  bool normals = false;
};

struct RenderArgs {
  ViewArgs views;
  EditArgs edits;
  std::string interpolation = "quadrilinear";
  double focal_depth_m = 0;
  double aperture = 1;
  bool gallery = false;
};

// The store with only the named channels (the sampler traces them all).
AttributeStore KeepChannels(const AttributeStore& all, const std::vector<std::string>& names) {
  AttributeStore kept(all.num_samples());
  for (const std::string& name : names) {
    const AttributeChannel& channel = all.Get(name);
    kept.Add(name, channel.components).values = channel.values;
  }
  return kept;
}

void RunBuild(const BuildArgs& args) {
  const scene::SceneSetup setup = LoadBuildScene(args.scene);

  render::LightSlabLayout layout;
  layout.focal_center = setup.view_target;
  layout.distance_m = args.distance_m > 0 ? args.distance_m : setup.view_distance_m;
  layout.uv_size_m = args.uv_size_m;
  layout.st_size_m = args.st_size_m;
  layout.uv_samples = args.uv_samples;
  layout.st_samples = args.st_samples;
  const raysets::LightSlab slab = render::MakeLightSlab(layout);

  scene::ShadingOptions shading;
  shading.shadows = !args.scene.no_shadows;
  std::vector<std::string> channels = {channel::kColor, channel::kDepth};
  if (args.normals) channels.push_back(channel::kNormal);
  const AttributeStore attributes =
      KeepChannels(scene::SampleRayset(setup.scene, slab, shading, "lightfield build"), channels);
  raysets::WriteRaysetFile(args.scene.output, slab, attributes);
  std::printf(
      "%s: %dx%d cameras over %.3g m x %dx%d samples over %.3g m, %.3g m apart, of the %s "
      "(%s)\n",
      args.scene.output.c_str(), args.uv_samples, args.uv_samples, args.uv_size_m, args.st_samples,
      args.st_samples, args.st_size_m, layout.distance_m, setup.description.c_str(),
      fmt::format("{}", fmt::join(channels, ", ")).c_str());
}

void RunRender(const RenderArgs& args) {
  // Everything that can be checked before the (large) slab is read.
  const Edits edits(args.edits);
  const render::SlabInterpolation interpolation =
      render::ParseSlabInterpolation(args.interpolation);
  const auto [width, height] = ParseSize(args.views.size, "--size");
  render::DrlfOptions drlf;
  if (args.focal_depth_m > 0) {
    drlf.focal_depth = args.focal_depth_m;
    drlf.aperture = args.aperture;
    drlf.Check();
  }
  std::vector<std::string> inputs = PrepareViews(args.views);
  const std::string& path = args.views.input;

  raysets::RaysetFile file = ReadRaysetFileOf<raysets::LightSlab>(path, "a light slab");
  const auto& slab = static_cast<const raysets::LightSlab&>(*file.rayset);
  render::LightSlabRenderOptions options;
  options.interpolation = interpolation;
  options.filter = edits.Apply(slab, &file.attributes);
  const render::LightSlabRenderer renderer(slab, file.attributes);
  file.attributes = AttributeStore();  // the renderer holds its own copy
  CheckInput(interpolation != render::SlabInterpolation::kDepthCorrected || renderer.has_depth(),
             "{}: --interpolation depth needs a slab with depth", path);
  const std::vector<PinholeCamera> cameras =
      ReadViewCameras(args.views, render::SlabCentreCamera(slab, width, height), &inputs);

  Progress progress("lightfield render", std::int64_t(cameras.size()));
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const render::BackwardRendering image = args.focal_depth_m > 0
                                                ? renderer.RenderDrlf(cameras[i], drlf, options)
                                                : renderer.Render(cameras[i], options);
    CheckInput(image.covered_pixels > 0,
               "camera {} sees nothing of the light slab in {}: its rays miss the sampled "
               "planes",
               i, path);
    WriteImage(ViewPath(args.views, i, inputs), LinearToSrgb8(image.color));
    progress.Advance();
  }
  if (args.gallery) {
    const std::string png = JoinPath(args.views.output_dir, "gallery.png");
    CheckNotAnInput(png, inputs);
    render::LightSlabRenderOptions base = options;
    WriteImage(png, render::ComposeGallery(render::RenderFilterGallery(
                        renderer, cameras.front(), render::DefaultGalleryFilters(), base)));
  }
  std::printf(
      "%s: %zu view%s of %s (%s%s%s)%s\n", args.views.output_dir.c_str(), cameras.size(),
      cameras.size() == 1 ? "" : "s", path.c_str(),
      args.focal_depth_m > 0 ? "drlf" : ToString(interpolation), options.filter ? ", filter " : "",
      options.filter ? options.filter->name().c_str() : "", args.gallery ? ", gallery.png" : "");
}

struct ImageArgs {
  std::string input;
  std::string output;
  EditArgs edits;
};

// An image file edited as a 2D rayset (3.4): the perspective image of its pixel centres,
// re-shaded, then rendered backward through the distortion filters (Eq. 3-12's warp among
// them).
void RunImage(const ImageArgs& args) {
  const Edits edits(args.edits);
  CheckNotAnInput(args.output, {args.input});
  const ImageF linear = Srgb8ToLinear(ReadImageRgb(args.input));
  const int w = linear.width(), h = linear.height();
  Intrinsics intrinsics;
  intrinsics.width = w;
  intrinsics.height = h;
  intrinsics.fx = intrinsics.fy = w;
  intrinsics.cx = 0.5 * w;
  intrinsics.cy = 0.5 * h;
  const raysets::PerspectiveImage image =
      raysets::PerspectiveImage::FromCamera(PinholeCamera(intrinsics, Isometry3::Identity()));
  // The lattice's order is the image's: x fastest.
  AttributeStore store(image.lattice().size());
  AttributeChannel& color = store.Add(channel::kColor, 3);
  for (int y = 0; y < h; ++y)
    std::copy(linear.row(y), linear.row(y) + 3 * w, color.at(std::int64_t(y) * w));
  const edit::DistortionFilterPtr filter = edits.Apply(image, &store);
  ImageF edited(w, h, 3);
  for (int y = 0; y < h; ++y)
    std::copy(color.at(std::int64_t(y) * w), color.at(std::int64_t(y + 1) * w), edited.row(y));
  WriteImage(args.output,
             LinearToSrgb8(filter ? edit::RenderFilteredImage(edited, *filter) : edited));
  std::printf("%s: %dx%d image %s%s%s\n", args.output.c_str(), w, h, args.input.c_str(),
              filter ? ", filter " : "", filter ? filter->name().c_str() : "");
}

}  // namespace

void AddLightfield(CLI::App& app) {
  CLI::App* lightfield = app.add_subcommand(
      "lightfield", "Light slabs (3.3.1): build from a scene, render backward, edit (3.4)");
  lightfield->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  CLI::App* build_cmd = lightfield->add_subcommand(
      "build", "Sample a light slab (uv camera plane x st focal plane) from a ray-traced scene");
  AddSceneBuildOptions(build_cmd, &build->scene, "Output slab file (.slab)");
  build_cmd->add_option("--uv-samples", build->uv_samples, "Cameras per side of the uv plane")
      ->capture_default_str();
  build_cmd->add_option("--st-samples", build->st_samples, "Samples per side of the st plane")
      ->capture_default_str();
  build_cmd->add_option("--uv-size", build->uv_size_m, "Side of the uv plane (m)")
      ->capture_default_str();
  build_cmd->add_option("--st-size", build->st_size_m, "Side of the st plane (m)")
      ->capture_default_str();
  build_cmd
      ->add_option("--distance", build->distance_m,
                   "Distance between the planes (m; 0: the scene's view distance)")
      ->capture_default_str();
  build_cmd->add_flag("--normals", build->normals, "Also store normals (for relighting)");
  build_cmd->callback([build] { RunBuild(*build); });

  auto render = std::make_shared<RenderArgs>();
  CLI::App* render_cmd = lightfield->add_subcommand(
      "render", "Render views of a light slab: DIR/0000.png, 0001.png ... one per camera");
  AddViewOptions(render_cmd, &render->views, "Light slab file (from lightfield build)", "640x480",
                 "at the slab's centre");
  render_cmd
      ->add_option("--interpolation", render->interpolation,
                   "nearest, bilinear-st, quadrilinear or depth (lumigraph-style)")
      ->check(CLI::IsMember({"nearest", "bilinear-st", "quadrilinear", "depth"}))
      ->capture_default_str();
  AddEditOptions(render_cmd, &render->edits);
  render_cmd->add_option("--focal-depth", render->focal_depth_m,
                         "Dynamically reparameterised rendering focused this far from the uv "
                         "plane (m; 0: off)");
  render_cmd
      ->add_option("--aperture", render->aperture,
                   "DRLF aperture radius in camera steps (with --focal-depth)")
      ->capture_default_str();
  render_cmd->add_flag("--gallery", render->gallery,
                       "Also write gallery.png: the first camera plain and under each filter "
                       "(Fig. 3-12)");
  render_cmd->callback([render] { RunRender(*render); });

  auto image = std::make_shared<ImageArgs>();
  CLI::App* image_cmd = lightfield->add_subcommand(
      "image",
      "Edit an image file as a 2D rayset: --reshade, then --filter (random, ripple-h, "
      "ripple-circular, warp: Eq. 3-12's velocity field on a grid)");
  image_cmd->add_option("IMAGE", image->input, "Image file (.png, .jpg, ...)")->required();
  image_cmd->add_option("-o,--output", image->output, "Output image (.png)")->required();
  AddEditOptions(image_cmd, &image->edits);
  image_cmd->callback([image] { RunImage(*image); });
}

}  // namespace rayset::cli
