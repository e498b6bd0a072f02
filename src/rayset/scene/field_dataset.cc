#include "rayset/scene/field_dataset.h"

#include <filesystem>

#include <fmt/format.h>

#include "rayset/core/disparity.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/progress.h"

namespace rayset::scene {
namespace {

std::string FramePath(const std::string& dir, std::size_t index, const char* suffix) {
  return (std::filesystem::path(dir) / fmt::format("{:04d}{}", index, suffix)).string();
}

std::string HeldOutDir(const std::string& dir) {
  return (std::filesystem::path(dir) / "heldout").string();
}

}  // namespace

RenderedView WriteView(const Scene& scene, const PinholeCamera& camera,
                       const ViewRenderOptions& options, const std::string& png_path,
                       const std::string& depth_path) {
  RenderedView view = RenderPinhole(scene, camera, options.shading, "", options.supersampling);
  WriteImage(png_path, LinearToSrgb8(view.color));
  WritePfm(depth_path, view.depth_z);
  return view;
}

ImageU8 DiffuseMask(const Scene& scene, const RenderedView& view) {
  const Image<std::int32_t>& ids = view.object_id;
  ImageU8 mask(ids.width(), ids.height(), 1, 0);
  for (int y = 0; y < ids.height(); ++y)
    for (int x = 0; x < ids.width(); ++x) {
      const std::int32_t id = ids.at(x, y);
      if (id >= 0 && scene.objects()[std::size_t(id)].material.specular.isZero())
        mask.at(x, y) = 255;
    }
  return mask;
}

std::vector<std::string> FieldDatasetFiles(const CameraRig& rig, const std::string& dir) {
  std::vector<std::string> files;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i)
    for (const char* suffix : {".png", "_depth.pfm", "_disparity.pfm"})
      files.push_back(FramePath(dir, i, suffix));
  files.push_back((std::filesystem::path(dir) / "transforms.json").string());
  const std::string heldout = HeldOutDir(dir);
  for (std::size_t i = 0; i < rig.heldout.size(); ++i)
    for (const char* suffix : {".png", "_depth.pfm", "_diffuse.png"})
      files.push_back(FramePath(heldout, i, suffix));
  if (!rig.heldout.empty())
    files.push_back((std::filesystem::path(heldout) / "transforms.json").string());
  return files;
}

void WriteFieldDataset(const Scene& scene, const CameraRig& rig, const ViewRenderOptions& options,
                       const std::string& dir) {
  CameraSet field;
  field.base_dir = dir;
  field.intrinsics = rig.cameras.front().intrinsics();
  field.field = rig.surface;
  const std::string heldout_dir = HeldOutDir(dir);
  CameraSet heldout;
  heldout.base_dir = heldout_dir;
  heldout.intrinsics = field.intrinsics;

  Progress progress("scene field", std::int64_t(rig.cameras.size() + rig.heldout.size()));
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const PinholeCamera& camera = rig.cameras[i];
    const RenderedView view = WriteView(scene, camera, options, FramePath(dir, i, ".png"),
                                        FramePath(dir, i, "_depth.pfm"));
    ImageF disparity(camera.width(), camera.height(), 1);
    for (int y = 0; y < camera.height(); ++y)
      for (int x = 0; x < camera.width(); ++x)
        disparity.at(x, y) = float(StereoDisparityFromDepth(
            view.depth_z.at(x, y), camera.intrinsics().fx, rig.baseline_m));
    CameraFrame frame;
    frame.disparity_path = FramePath(dir, i, "_disparity.pfm");
    WritePfm(frame.disparity_path, disparity);
    frame.image_path = FramePath(dir, i, ".png");
    frame.camera = camera;
    frame.grid = rig.grid[i];
    field.frames.push_back(frame);
    progress.Advance();
  }
  for (std::size_t i = 0; i < rig.heldout.size(); ++i) {
    const RenderedView view =
        WriteView(scene, rig.heldout[i], options, FramePath(heldout_dir, i, ".png"),
                  FramePath(heldout_dir, i, "_depth.pfm"));
    CameraFrame frame;
    frame.image_path = FramePath(heldout_dir, i, ".png");
    frame.mask_path = FramePath(heldout_dir, i, "_diffuse.png");
    WriteImage(frame.mask_path, DiffuseMask(scene, view));
    frame.camera = rig.heldout[i];
    heldout.frames.push_back(frame);
    progress.Advance();
  }
  WriteTransforms((std::filesystem::path(dir) / "transforms.json").string(), field);
  if (!heldout.frames.empty())
    WriteTransforms((std::filesystem::path(heldout_dir) / "transforms.json").string(), heldout);
}

}  // namespace rayset::scene
