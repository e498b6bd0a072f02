// rayset spiral: spiral texture mapping (4.2): build spiral textures of a mesh or a scene's mesh
// object from photos (given or ray traced around it), render them from new cameras, compare
// held-out views with the ray-traced truth, and describe a .spiral file.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/limits.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/scene_loader.h"
#include "rayset/scene/scene_objects.h"
#include "rayset/spiral/shiny_object.h"
#include "rayset/spiral/spiral_build.h"
#include "rayset/spiral/spiral_compress.h"
#include "rayset/spiral/spiral_file.h"
#include "rayset/spiral/spiral_render.h"
#include "rayset/spiral/support_rect_json.h"

namespace rayset::cli {
namespace {

// The most photos `spiral build` ray traces.
constexpr int kMaxPhotos = 1000;

struct BuildArgs {
  std::string mesh;
  std::string object;
  bool glossy = false;
  bool matte = false;
  std::string photos;
  std::string k = "1/24";
  std::string rects;
  std::string output;
  std::string mesh_up = "y";
  std::string compress = "raw";
  double pixels_per_m = 128;
  double perspective_m = 0;
  int photo_count = 80;
  int photo_size = 256;
  int max_layers = 4;
  int threads = 0;
};

struct EvalArgs {
  std::string input;
  std::string mesh;
  std::string object;
  bool glossy = false;
  bool matte = false;
  std::string mesh_up = "y";
  std::string output_dir;
  int views = 4;
  int size = 256;
  int threads = 0;
};

struct RenderArgs {
  std::string input;
  std::string cameras;
  std::string output_dir;
  bool vi_only = false;
  int threads = 0;
};

// "1/24" or "0.0417".
double ParseK(const std::string& text) {
  double numerator = 0, denominator = 1;
  char slash = 0, rest = 0;
  const int n = std::sscanf(text.c_str(), "%lf%c%lf%c", &numerator, &slash, &denominator, &rest);
  const bool fraction = n == 3 && slash == '/';
  CheckInput(fraction || (n == 1 && std::sscanf(text.c_str(), "%lf%c", &numerator, &rest) == 1),
             "--k '{}' must be a number or a fraction such as 1/24", text);
  const double k = fraction ? numerator / denominator : numerator;
  raysets::CheckSpiralK(k);
  return k;
}

// The object of `SCENE|MESH`: a scene ("default" or a .json description, scene_loader.h) gives
// its mesh object `object` (by name or id; default its only mesh) with the scene's lights, made
// glossy (ShinyMaterial) when `glossy`; a mesh file gives the object of spiral/shiny_object.h,
// shiny or, `matte`, without highlights.
scene::Scene LoadObject(const std::string& spec, const std::string& object,
                        const std::string& mesh_up, bool glossy, bool matte) {
  const bool is_scene =
      spec == "default" || (spec.size() > 5 && spec.compare(spec.size() - 5, 5, ".json") == 0);
  if (!is_scene) {
    CheckInput(object.empty() && !glossy,
               "--object and --glossy apply to a scene's object; {} is a mesh file", spec);
    CheckInput(std::filesystem::is_regular_file(spec), "{}: no such mesh or scene file", spec);
    return spiral::MakeMeshObjectScene(spec, mesh_up[0],
                                       matte ? spiral::MatteMaterial() : spiral::ShinyMaterial());
  }
  CheckInput(!matte, "--matte applies to a mesh file; {} is a scene, whose materials are its own",
             spec);
  const scene::SceneSetup setup = scene::LoadScene(spec, mesh_up[0]);
  const scene::Material shiny = spiral::ShinyMaterial();
  return scene::IsolateMeshObject(setup.scene, scene::FindObject(setup.scene, object),
                                  "spiral textures are built of a mesh object",
                                  glossy ? &shiny : nullptr);
}

std::vector<spiral::Photo> LoadPhotos(const std::string& path) {
  const CameraSet set = ReadTransforms(path);
  CheckInput(!set.frames.empty(), "{}: no frames, so no photos with cameras", path);
  std::vector<spiral::Photo> photos;
  for (std::size_t i = 0; i < set.frames.size(); ++i) {
    const CameraFrame& frame = set.frames[i];
    CheckInput(!frame.file_path.empty(), "{}: frame {} names no image", path, i);
    ImageU8 rgb = ReadImageRgb(frame.image_path);
    CheckInput(rgb.width() == frame.camera.width() && rgb.height() == frame.camera.height(),
               "{}: frame {} image {} is {}x{}, its camera {}x{}", path, i, frame.image_path,
               rgb.width(), rgb.height(), frame.camera.width(), frame.camera.height());
    photos.push_back({frame.camera, std::move(rgb)});
  }
  return photos;
}

void RunBuild(const BuildArgs& args) {
  SetNumThreads(args.threads);
  spiral::BuildOptions options;
  options.k = ParseK(args.k);
  options.max_layers = args.max_layers;
  options.Check();
  std::vector<std::string> inputs = {args.mesh};
  if (!args.photos.empty()) inputs.push_back(args.photos);
  if (!args.rects.empty()) inputs.push_back(args.rects);
  CheckNotAnInput(args.output, inputs);
  // The ray-traced photos are held in memory together.
  CheckInput(std::int64_t{args.photo_count} * args.photo_size * args.photo_size <= kMaxImagePixels,
             "--photo-count {} photos of {}x{} px exceed the limit of {} pixels in all",
             args.photo_count, args.photo_size, args.photo_size, kMaxImagePixels);
  const scene::Scene scene =
      LoadObject(args.mesh, args.object, args.mesh_up, args.glossy, args.matte);
  std::vector<spiral::SupportRect> rects =
      args.rects.empty() ? spiral::BoxSupportRects(scene.bounds(), 0.02, args.pixels_per_m)
                         : spiral::ReadSupportRects(args.rects);
  if (args.perspective_m != 0) spiral::SetPerspectiveCentres(args.perspective_m, &rects);
  spiral::CheckEnclosesObject(rects, scene);
  std::vector<spiral::Photo> photos;
  if (args.photos.empty()) {
    spiral::PhotoRigOptions rig;
    rig.count = args.photo_count;
    rig.width = rig.height = args.photo_size;
    photos = spiral::RenderPhotosAround(scene, rig);
  } else {
    photos = LoadPhotos(args.photos);
  }
  spiral::SpiralObject object = spiral::BuildSpiralObject(scene, rects, photos, options);
  if (args.compress != "raw") {
    for (spiral::SpiralTextureData& texture : object.textures) {
      texture.code = args.compress == "palette" ? spiral::EncodePalette(texture.vd, {})
                                                : spiral::EncodeVq(texture.vd, {});
    }
  }
  spiral::WriteSpiralFile(args.output, object);
  std::printf(
      "%s: %zu textures, %d directions each (k = %.5g), view-independent %.1f KB, "
      "view-dependent %.1f KB (%s)\n",
      args.output.c_str(), object.textures.size(),
      object.textures.front().geometry.directions().count(), options.k,
      object.ViewIndependentBytes() / 1e3, object.ViewDependentBytes() / 1e3,
      args.compress.c_str());
}

void RunRender(const RenderArgs& args) {
  SetNumThreads(args.threads);
  const spiral::SpiralObject object = spiral::ReadSpiralFile(args.input);
  const CameraSet cameras = ReadTransforms(args.cameras);
  CheckInput(!cameras.frames.empty(), "{}: no cameras", args.cameras);
  std::vector<std::string> inputs = CameraSetFiles(args.cameras, cameras);
  inputs.push_back(args.input);
  std::vector<std::string> outputs;
  for (std::size_t i = 0; i < cameras.frames.size(); ++i) {
    outputs.push_back(JoinPath(args.output_dir, fmt::format("{:04d}.png", i)));
    CheckNotAnInput(outputs.back(), inputs);
  }
  PrepareOutputDir(args.output_dir, inputs);
  const spiral::SpiralRenderer renderer(object);
  spiral::SpiralRenderOptions options;
  options.view_dependent = !args.vi_only;
  Progress progress("spiral render", std::int64_t(cameras.frames.size()));
  for (std::size_t i = 0; i < cameras.frames.size(); ++i) {
    ImageU8 rgb;
    renderer.Render(cameras.frames[i].camera, options, &rgb);
    WriteImage(outputs[i], rgb);
    progress.Advance();
  }
}

// Held-out views of the object rendered from the spiral textures (both steps and the first
// alone) beside the ray-traced truth: per view the silhouettes' IoU, the pixels only one of them
// shows as object, and the PSNR over the union of both object masks and over the truth's alone.
void RunEval(const EvalArgs& args) {
  SetNumThreads(args.threads);
  const spiral::SpiralObject object = spiral::ReadSpiralFile(args.input);
  const scene::Scene scene =
      LoadObject(args.mesh, args.object, args.mesh_up, args.glossy, args.matte);
  PrepareOutputDir(args.output_dir, {args.input, args.mesh});
  const spiral::SpiralRenderer renderer(object);
  spiral::SpiralRenderOptions vi_only;
  vi_only.view_dependent = false;
  spiral::TruthComparison mean_full, mean_vi;
  const std::vector<PinholeCamera> cameras =
      spiral::HeldOutCameras(scene.bounds(), args.views, args.size);
  const double share = 1.0 / double(cameras.size());
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const scene::RenderedView truth = scene::RenderPinhole(scene, cameras[i], {});
    const ImageU8 truth_rgb = LinearToSrgb8(truth.color);
    ImageU8 full, vi, mask;
    renderer.Render(cameras[i], {}, &full, &mask);
    renderer.Render(cameras[i], vi_only, &vi);
    const spiral::TruthComparison f =
        spiral::CompareWithTruth(full, mask, truth_rgb, truth.object_id);
    const spiral::TruthComparison v =
        spiral::CompareWithTruth(vi, mask, truth_rgb, truth.object_id);
    mean_full.iou += share * f.iou;
    mean_full.union_psnr_db += share * f.union_psnr_db;
    mean_full.truth_psnr_db += share * f.truth_psnr_db;
    mean_vi.union_psnr_db += share * v.union_psnr_db;
    mean_vi.truth_psnr_db += share * v.truth_psnr_db;
    WriteImage(JoinPath(args.output_dir, fmt::format("{:02d}_spiral.png", i)), full);
    WriteImage(JoinPath(args.output_dir, fmt::format("{:02d}_truth.png", i)), truth_rgb);
    WriteImage(JoinPath(args.output_dir, fmt::format("{:02d}_vi.png", i)), vi);
    std::printf(
        "view %zu: silhouette IoU %.4f (%d pixels object only in the render, %d only in the "
        "truth); PSNR over both masks %.2f dB (view-independent only %.2f), over the truth's "
        "object pixels %.2f dB (%.2f)\n",
        i, f.iou, f.render_only_px, f.truth_only_px, f.union_psnr_db, v.union_psnr_db,
        f.truth_psnr_db, v.truth_psnr_db);
  }
  std::printf(
      "mean of %zu views: silhouette IoU %.4f; PSNR over both masks %.2f dB (view-independent "
      "only %.2f), over the truth's object pixels %.2f dB (%.2f)\n",
      cameras.size(), mean_full.iou, mean_full.union_psnr_db, mean_vi.union_psnr_db,
      mean_full.truth_psnr_db, mean_vi.truth_psnr_db);
}

void RunInfo(const std::string& path) {
  const spiral::SpiralObject object = spiral::ReadSpiralFile(path);
  std::printf("%s: spiral textures, format version %u, %lld bytes\n", path.c_str(),
              spiral::kSpiralFileVersion, static_cast<long long>(std::filesystem::file_size(path)));
  for (const std::string& line : spiral::DescribeSpiralObject(object))
    std::printf("%s\n", line.c_str());
}

}  // namespace

void AddSpiral(CLI::App& app) {
  CLI::App* spiral = app.add_subcommand("spiral", "Spiral texture mapping (4.2)");
  spiral->require_subcommand(1);

  auto build_args = std::make_shared<BuildArgs>();
  CLI::App* build = spiral->add_subcommand(
      "build", "Spiral textures of a mesh from photos (given, or ray traced around it)");
  build
      ->add_option("SCENE|MESH", build_args->mesh,
                   "A mesh file (PLY, OBJ, ...), stood up 1 m tall and made shiny, or a scene "
                   "(default or a .json) whose mesh object --object is taken with its lights")
      ->required();
  build->add_option("--object", build_args->object,
                    "Name or id of the scene's mesh object (default: its only mesh)");
  build->add_flag("--glossy", build_args->glossy,
                  "Give the scene's object the shiny material used for mesh files");
  build->add_flag("--matte", build_args->matte,
                  "Give a mesh file's object its albedo without highlights (default: shiny)");
  build->add_option("-o,--output", build_args->output, "Output .spiral file")->required();
  build->add_option("--photos", build_args->photos,
                    "transforms.json of calibrated photos (default: ray traced around the mesh)");
  build->add_option("--k", build_args->k, "Spiral density k in [1/256, 1/4] (Eq. 4-4)")
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              ParseK(text);
              return std::string();
            } catch (const InputError& e) {
              return std::string(e.what());
            }
          },
          "K or 1/N"))
      ->capture_default_str();
  build->add_option("--rects", build_args->rects,
                    "Support rectangles JSON (default: the faces of a box around the mesh)");
  build
      ->add_option("--pixels-per-m", build_args->pixels_per_m,
                   "Box faces' resolution in the perpendicular direction")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  build->add_option("--perspective", build_args->perspective_m,
                    "Perspective layered depth images: centres of projection this many metres in "
                    "front of each rectangle's centre (default: parallel projection)");
  build->add_option("--photo-count", build_args->photo_count, "Ray-traced photos")
      ->check(CLI::Range(1, kMaxPhotos))
      ->capture_default_str();
  build->add_option("--photo-size", build_args->photo_size, "Side of a ray-traced photo (px)")
      ->check(CLI::Range(1, kMaxImageSide))
      ->capture_default_str();
  build->add_option("--max-layers", build_args->max_layers, "Layers per depth-image pixel")
      ->check(CLI::Range(1, 255))
      ->capture_default_str();
  build
      ->add_option("--compress", build_args->compress,
                   "View-dependent images: raw, palette (256 colours) or vq (12-D VQ)")
      ->check(CLI::IsMember({"raw", "palette", "vq"}))
      ->capture_default_str();
  AddMeshUpOption(build, &build_args->mesh_up);
  AddThreadsOption(build, &build_args->threads);
  build->callback([build_args] { RunBuild(*build_args); });

  auto render_args = std::make_shared<RenderArgs>();
  CLI::App* render =
      spiral->add_subcommand("render", "Render a .spiral file: DIR/0000.png, one per camera");
  render->add_option("SPIRAL", render_args->input, ".spiral file")
      ->required()
      ->check(CLI::ExistingFile);
  render->add_option("--cameras", render_args->cameras, "transforms.json of the wanted cameras")
      ->required()
      ->check(CLI::ExistingFile);
  render->add_option("-o,--output", render_args->output_dir, "Output folder")->required();
  render->add_flag("--vi-only", render_args->vi_only,
                   "Render the view-independent component alone (the first step of 4.2.5)");
  AddThreadsOption(render, &render_args->threads);
  render->callback([render_args] { RunRender(*render_args); });

  auto eval_args = std::make_shared<EvalArgs>();
  CLI::App* eval = spiral->add_subcommand(
      "eval",
      "Held-out views from the spiral textures beside the ray-traced truth, with silhouette IoU "
      "and PSNR");
  eval->add_option("SPIRAL", eval_args->input, ".spiral file")
      ->required()
      ->check(CLI::ExistingFile);
  eval->add_option("SCENE|MESH", eval_args->mesh, "What the file was built of (as for build)")
      ->required();
  eval->add_option("--object", eval_args->object, "The scene's mesh object (as for build)");
  eval->add_flag("--glossy", eval_args->glossy, "The object made glossy (as for build)");
  eval->add_flag("--matte", eval_args->matte, "The mesh file's object matte (as for build)");
  AddMeshUpOption(eval, &eval_args->mesh_up);
  eval->add_option("-o,--output", eval_args->output_dir,
                   "Output folder: NN_spiral.png, NN_truth.png, NN_vi.png")
      ->required();
  eval->add_option("--views", eval_args->views, "Held-out views from random directions")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  eval->add_option("--size", eval_args->size, "Side of a view (px)")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  AddThreadsOption(eval, &eval_args->threads);
  eval->callback([eval_args] { RunEval(*eval_args); });

  auto info_path = std::make_shared<std::string>();
  CLI::App* info = spiral->add_subcommand("info", "Directions, resolutions and sizes of a .spiral");
  info->add_option("SPIRAL", *info_path, ".spiral file")->required()->check(CLI::ExistingFile);
  info->callback([info_path] { RunInfo(*info_path); });
}

}  // namespace rayset::cli
