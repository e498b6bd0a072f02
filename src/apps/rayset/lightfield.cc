// rayset lightfield: light slabs (3.2.3, 3.3.1) built from a ray-traced scene and rendered
// backward, with the distortion and re-shading filters of 3.4.
#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/edit/filter_spec.h"
#include "rayset/raysets/rayset_file.h"
#include "rayset/render/filter_gallery.h"
#include "rayset/render/light_slab_layout.h"
#include "rayset/render/light_slab_renderer.h"
#include "rayset/scene/rayset_sampler.h"
#include "rayset/scene/scene_loader.h"

namespace rayset::cli {
namespace {

struct BuildArgs {
  std::string scene = "default";
  std::string output;
  std::string mesh_up = "y";
  int uv_samples = 16;
  int st_samples = 128;
  double uv_size_m = 0.5;
  double st_size_m = 3;
  double distance_m = 0;
  bool normals = false;
  bool no_shadows = false;
  int threads = 0;
};

struct RenderArgs {
  std::string slab;
  std::string cameras;
  std::string output_dir;
  std::string size = "640x480";
  std::string interpolation = "quadrilinear";
  std::vector<std::string> filters;
  std::vector<std::string> reshades;
  double focal_depth_m = 0;
  double aperture = 1;
  bool gallery = false;
  int threads = 0;
};

std::array<int, 2> ParseSize(const std::string& text) {
  int a = 0, b = 0;
  char x = 0, rest = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d%c", &a, &x, &b, &rest);
  CheckInput(n == 3 && (x == 'x' || x == 'X') && a > 0 && b > 0,
             "--size '{}' must look like 640x480 (two positive integers)", text);
  return {a, b};
}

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
  CheckInput(args.mesh_up.size() == 1, "--mesh-up '{}' must be x, y or z", args.mesh_up);
  std::vector<std::string> inputs;
  if (args.scene != "default" && !args.scene.empty()) inputs.push_back(args.scene);
  CheckNotAnInput(args.output, inputs);
  SetNumThreads(args.threads);
  const scene::SceneSetup setup = scene::LoadScene(args.scene, args.mesh_up[0]);

  LightSlabLayout layout;
  layout.focal_center = setup.view_target;
  layout.distance_m = args.distance_m > 0 ? args.distance_m : setup.view_distance_m;
  layout.uv_size_m = args.uv_size_m;
  layout.st_size_m = args.st_size_m;
  layout.uv_samples = args.uv_samples;
  layout.st_samples = args.st_samples;
  const raysets::LightSlab slab = MakeLightSlab(layout);

  scene::ShadingOptions shading;
  shading.shadows = !args.no_shadows;
  std::vector<std::string> channels = {channel::kColor, channel::kDepth};
  if (args.normals) channels.push_back(channel::kNormal);
  const AttributeStore attributes =
      KeepChannels(scene::SampleRayset(setup.scene, slab, shading, "lightfield build"), channels);
  raysets::WriteRaysetFile(args.output, slab, attributes);
  std::printf(
      "%s: %dx%d cameras over %.3g m x %dx%d samples over %.3g m, %.3g m apart, of the %s "
      "(%s)\n",
      args.output.c_str(), args.uv_samples, args.uv_samples, args.uv_size_m, args.st_samples,
      args.st_samples, args.st_size_m, layout.distance_m, setup.description.c_str(),
      fmt::format("{}", fmt::join(channels, ", ")).c_str());
}

// Reads the slab file; InputError unless it holds a light slab.
raysets::RaysetFile ReadSlab(const std::string& path) {
  raysets::RaysetFile file = raysets::ReadRaysetFile(path);
  CheckInput(dynamic_cast<const raysets::LightSlab*>(file.rayset.get()) != nullptr,
             "{}: holds a '{}' rayset, not a light slab", path, file.rayset->type());
  return file;
}

void RunRender(const RenderArgs& args) {
  // Everything that can be checked before the (large) slab is read.
  std::vector<edit::FilterSpec> filter_specs, reshade_specs;
  for (const std::string& text : args.filters) {
    filter_specs.push_back(edit::ParseFilterSpec(text));
    edit::CheckDistortionFilterSpec(filter_specs.back());
  }
  for (const std::string& text : args.reshades) {
    reshade_specs.push_back(edit::ParseFilterSpec(text));
    edit::CheckReshadingFilterSpec(reshade_specs.back());
  }
  const SlabInterpolation interpolation = ParseSlabInterpolation(args.interpolation);
  const auto [width, height] = ParseSize(args.size);
  DrlfOptions drlf;
  if (args.focal_depth_m > 0) {
    drlf.focal_depth = args.focal_depth_m;
    drlf.aperture = args.aperture;
    drlf.Check();
  }
  std::vector<std::string> inputs = {args.slab};
  if (!args.cameras.empty()) inputs.push_back(args.cameras);
  PrepareOutputDir(args.output_dir, inputs);
  SetNumThreads(args.threads);

  raysets::RaysetFile file = ReadSlab(args.slab);
  const auto& slab = static_cast<const raysets::LightSlab&>(*file.rayset);
  std::vector<edit::ReshadingFilterPtr> reshading;
  for (const edit::FilterSpec& spec : reshade_specs)
    reshading.push_back(edit::MakeReshadingFilter(spec, slab.lattice()));
  edit::ApplyReshading(reshading, slab, file.attributes);
  std::vector<edit::DistortionFilterPtr> filters;
  for (const edit::FilterSpec& spec : filter_specs)
    filters.push_back(edit::MakeDistortionFilter(spec, slab.lattice()));

  LightSlabRenderOptions options;
  options.interpolation = interpolation;
  if (!filters.empty()) options.filter = std::make_shared<edit::ComposedFilter>(filters);
  const LightSlabRenderer renderer(slab, file.attributes);
  file.attributes = AttributeStore();  // the renderer holds its own copy
  CheckInput(interpolation != SlabInterpolation::kDepthCorrected || renderer.has_depth(),
             "{}: --interpolation depth needs a slab with depth", args.slab);

  std::vector<PinholeCamera> cameras;
  const PinholeCamera centre = SlabCentreCamera(slab, width, height);
  if (args.cameras.empty()) {
    cameras.push_back(centre);
  } else {
    const CameraSet set = ReadTransforms(args.cameras, &centre.intrinsics());
    CheckInput(!set.frames.empty(), "{}: no frames", args.cameras);
    for (const CameraFrame& frame : set.frames) cameras.push_back(frame.camera);
  }

  Progress progress("lightfield render", std::int64_t(cameras.size()));
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const BackwardRendering image = args.focal_depth_m > 0
                                        ? renderer.RenderDrlf(cameras[i], drlf, options)
                                        : renderer.Render(cameras[i], options);
    CheckInput(image.covered_pixels > 0,
               "camera {} sees nothing of the light slab in {}: its rays miss the sampled "
               "planes",
               i, args.slab);
    const std::string png = JoinPath(args.output_dir, fmt::format("{:04d}.png", i));
    CheckNotAnInput(png, inputs);
    WriteImage(png, LinearToSrgb8(image.color));
    progress.Advance();
  }
  if (args.gallery) {
    const std::string png = JoinPath(args.output_dir, "gallery.png");
    CheckNotAnInput(png, inputs);
    LightSlabRenderOptions base = options;
    WriteImage(png, ComposeGallery(RenderFilterGallery(renderer, cameras.front(),
                                                       DefaultGalleryFilters(), base)));
  }
  std::printf(
      "%s: %zu view%s of %s (%s%s%s)%s\n", args.output_dir.c_str(), cameras.size(),
      cameras.size() == 1 ? "" : "s", args.slab.c_str(),
      args.focal_depth_m > 0 ? "drlf" : ToString(interpolation), filters.empty() ? "" : ", filter ",
      options.filter ? options.filter->name().c_str() : "", args.gallery ? ", gallery.png" : "");
}

}  // namespace

void AddLightfield(CLI::App& app) {
  CLI::App* lightfield = app.add_subcommand(
      "lightfield", "Light slabs (3.3.1): build from a scene, render backward, edit (3.4)");
  lightfield->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  CLI::App* build_cmd = lightfield->add_subcommand(
      "build", "Sample a light slab (uv camera plane x st focal plane) from a ray-traced scene");
  build_cmd
      ->add_option("SCENE", build->scene,
                   "'default' (the built-in scene), a mesh (.ply, .obj, ...) or a .json")
      ->capture_default_str();
  build_cmd->add_option("-o,--output", build->output, "Output slab file (.slab)")->required();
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
  build_cmd->add_option("--mesh-up", build->mesh_up, "Up axis of a mesh file: x, y or z")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  build_cmd->add_flag("--no-shadows", build->no_shadows, "Do not trace shadow rays");
  build_cmd->add_option("--threads", build->threads, "Worker threads (0: one per core)");
  build_cmd->callback([build] { RunBuild(*build); });

  auto render = std::make_shared<RenderArgs>();
  CLI::App* render_cmd = lightfield->add_subcommand(
      "render", "Render views of a light slab: DIR/0000.png, 0001.png ... one per camera");
  render_cmd->add_option("SLAB", render->slab, "Light slab file (from lightfield build)")
      ->required();
  render_cmd->add_option("--cameras", render->cameras,
                         "Cameras (transforms.json; default: one at the slab's centre)");
  render_cmd->add_option("-o,--output", render->output_dir, "Output folder")->required();
  render_cmd->add_option("--size", render->size, "Size WxH of the default camera")
      ->capture_default_str();
  render_cmd
      ->add_option("--interpolation", render->interpolation,
                   "nearest, bilinear-st, quadrilinear or depth (lumigraph-style)")
      ->capture_default_str();
  render_cmd
      ->add_option("--filter", render->filters,
                   "Distortion filter NAME[:k=..,lambda=..] (random, wide-angle, ripple-h, "
                   "ripple-v, ripple-circular); repeat to compose, in order")
      ->take_all()
      ->expected(1);
  render_cmd
      ->add_option("--reshade", render->reshades,
                   "Re-shading filter NAME[:key=value,..] (gamma, brightness-contrast, "
                   "color-matrix, lut, paint, cut, relight); repeat to apply in order")
      ->take_all()
      ->expected(1);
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
  render_cmd->add_option("--threads", render->threads, "Worker threads (0: one per core)");
  render_cmd->callback([render] { RunRender(*render); });
}

}  // namespace rayset::cli
