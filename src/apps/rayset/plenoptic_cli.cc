#include "apps/rayset/plenoptic_cli.h"

#include <cstdio>

#include <fmt/format.h>

#include "apps/rayset/cli_util.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/parallel.h"
#include "rayset/edit/reshading_filter.h"

namespace rayset::cli {

void AddSceneBuildOptions(CLI::App* command, SceneBuildArgs* args, const std::string& output_help) {
  command
      ->add_option("SCENE", args->scene,
                   "'default' (the built-in scene), a mesh (.ply, .obj, ...) or a .json")
      ->capture_default_str();
  command->add_option("-o,--output", args->output, output_help)->required();
  AddMeshUpOption(command, &args->mesh_up);
  command->add_flag("--no-shadows", args->no_shadows, "Do not trace shadow rays");
  AddThreadsOption(command, &args->threads);
}

scene::SceneSetup LoadBuildScene(const SceneBuildArgs& args) {
  std::vector<std::string> inputs;
  if (args.scene != "default" && !args.scene.empty()) inputs.push_back(args.scene);
  CheckNotAnInput(args.output, inputs);
  SetNumThreads(args.threads);
  return scene::LoadScene(args.scene, args.mesh_up[0]);
}

void AddViewOptions(CLI::App* command, ViewArgs* args, const std::string& input_help,
                    const std::string& default_size, const std::string& default_camera) {
  args->size = default_size;
  command->add_option("FILE", args->input, input_help)->required();
  command->add_option("--cameras", args->cameras,
                      "Cameras (transforms.json; default: one " + default_camera + ")");
  command->add_option("-o,--output", args->output_dir, "Output folder")->required();
  command->add_option("--size", args->size, "Size of the default camera")
      ->check(SizeValidator("--size"))
      ->capture_default_str();
  AddThreadsOption(command, &args->threads);
}

std::vector<std::string> PrepareViews(const ViewArgs& args) {
  std::vector<std::string> inputs = {args.input};
  if (!args.cameras.empty()) inputs.push_back(args.cameras);
  PrepareOutputDir(args.output_dir, inputs);
  SetNumThreads(args.threads);
  return inputs;
}

std::vector<PinholeCamera> ReadViewCameras(const ViewArgs& args,
                                           const PinholeCamera& default_camera,
                                           std::vector<std::string>* inputs) {
  if (args.cameras.empty()) return {default_camera};
  const CameraSet set = ReadTransforms(args.cameras, &default_camera.intrinsics());
  CheckInput(!set.frames.empty(), "{}: no frames", args.cameras);
  for (const std::string& file : CameraSetFiles(args.cameras, set)) inputs->push_back(file);
  std::vector<PinholeCamera> cameras;
  for (const CameraFrame& frame : set.frames) cameras.push_back(frame.camera);
  return cameras;
}

std::string ViewPath(const ViewArgs& args, std::size_t index,
                     const std::vector<std::string>& inputs) {
  const std::string png = JoinPath(args.output_dir, fmt::format("{:04d}.png", index));
  CheckNotAnInput(png, inputs);
  return png;
}

void AddEditOptions(CLI::App* command, EditArgs* args) {
  command
      ->add_option("--filter", args->filters,
                   "Distortion filter NAME[:k=..,lambda=..] (random, wide-angle, ripple-h, "
                   "ripple-v, ripple-circular, warp); repeat to compose, in order")
      ->take_all()
      ->expected(1);
  command
      ->add_option("--reshade", args->reshades,
                   "Re-shading filter NAME[:key=value,..] (gamma, brightness-contrast, "
                   "color-matrix, lut, paint, cut, relight); repeat to apply in order")
      ->take_all()
      ->expected(1);
}

Edits::Edits(const EditArgs& args) {
  for (const std::string& text : args.filters) {
    filters_.push_back(edit::ParseFilterSpec(text));
    edit::CheckDistortionFilterSpec(filters_.back());
  }
  for (const std::string& text : args.reshades) {
    reshades_.push_back(edit::ParseFilterSpec(text));
    edit::CheckReshadingFilterSpec(reshades_.back());
  }
}

edit::DistortionFilterPtr Edits::Apply(const Rayset& rayset, AttributeStore* attributes) const {
  std::vector<edit::ReshadingFilterPtr> reshading;
  for (const edit::FilterSpec& spec : reshades_)
    reshading.push_back(edit::MakeReshadingFilter(spec, rayset.lattice()));
  edit::ApplyReshading(reshading, rayset, *attributes);
  std::vector<edit::DistortionFilterPtr> filters;
  for (const edit::FilterSpec& spec : filters_)
    filters.push_back(edit::MakeDistortionFilter(spec, rayset.lattice()));
  if (filters.empty()) return nullptr;
  return std::make_shared<edit::ComposedFilter>(filters);
}

}  // namespace rayset::cli
