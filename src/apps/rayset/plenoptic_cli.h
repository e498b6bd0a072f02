#pragma once

// What `rayset lightfield` and `rayset mosaic` share: the options of building a rayset from a
// ray-traced scene, of rendering views of a rayset file, and the edits of 3.4 (--filter,
// --reshade) applied before rendering.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "rayset/core/attributes.h"
#include "rayset/core/camera.h"
#include "rayset/core/error.h"
#include "rayset/core/rayset.h"
#include "rayset/edit/distortion_filter.h"
#include "rayset/edit/filter_spec.h"
#include "rayset/raysets/rayset_file.h"
#include "rayset/scene/scene_loader.h"

namespace rayset::cli {

// The options of `… build SCENE -o FILE`.
struct SceneBuildArgs {
  std::string scene = "default";
  std::string output;
  std::string mesh_up = "y";
  bool no_shadows = false;
  int threads = 0;
};
void AddSceneBuildOptions(CLI::App* command, SceneBuildArgs* args, const std::string& output_help);
// Checks the arguments (the output must not be the scene), sets the thread count and loads the
// scene.
scene::SceneSetup LoadBuildScene(const SceneBuildArgs& args);

// The options of `… render FILE -o DIR`: the views, one PNG per camera.
struct ViewArgs {
  std::string input;
  std::string cameras;
  std::string output_dir;
  std::string size;
  int threads = 0;
};
// `default_size` is the default of --size, `default_camera` says where the default camera is.
void AddViewOptions(CLI::App* command, ViewArgs* args, const std::string& input_help,
                    const std::string& default_size, const std::string& default_camera);
// Checks the output folder against the inputs, makes it and sets the thread count; returns the
// inputs (the rayset file and the cameras).
std::vector<std::string> PrepareViews(const ViewArgs& args);
// The cameras of --cameras (transforms.json; frames without intrinsics take those of
// `default_camera`), or `default_camera` alone without it. Adds the files the cameras' file
// names (its images) to `inputs`.
std::vector<PinholeCamera> ReadViewCameras(const ViewArgs& args,
                                           const PinholeCamera& default_camera,
                                           std::vector<std::string>* inputs);
// DIR/0000.png … for view `index`; throws InputError when it is one of `inputs`.
std::string ViewPath(const ViewArgs& args, std::size_t index,
                     const std::vector<std::string>& inputs);

// The rayset file at `path`; throws InputError unless its rayset is a T (`what` names it).
template <typename T>
raysets::RaysetFile ReadRaysetFileOf(const std::string& path, const std::string& what) {
  raysets::RaysetFile file = raysets::ReadRaysetFile(path);
  CheckInput(dynamic_cast<const T*>(file.rayset.get()) != nullptr,
             "{}: holds a '{}' rayset, not {}", path, file.rayset->type(), what);
  return file;
}

// --filter (distortion filters, 3.4.1) and --reshade (re-shading filters, 3.4.2), repeatable.
struct EditArgs {
  std::vector<std::string> filters;
  std::vector<std::string> reshades;
};
void AddEditOptions(CLI::App* command, EditArgs* args);
// The filters named on the command line, checked by name and keys before the (large) rayset
// is read; their values are checked against the rayset by Apply.
class Edits {
 public:
  explicit Edits(const EditArgs& args);
  // Re-shades `attributes` in order and returns the distortion filters composed in order
  // (null for none); throws InputError for values the rayset's lattice does not accept.
  edit::DistortionFilterPtr Apply(const Rayset& rayset, AttributeStore* attributes) const;

 private:
  std::vector<edit::FilterSpec> filters_, reshades_;
};

}  // namespace rayset::cli
