#pragma once

#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/camera_rig.h"
#include "rayset/scene/scene.h"

namespace rayset::scene {

// How the views of a ground-truth dataset are rendered.
struct ViewRenderOptions {
  ShadingOptions shading;
  // Rays per pixel along each axis, box-filtered: a camera integrates over its pixels, and one
  // ray per pixel aliases fine textures differently in every view. Depth and masks come from the
  // centre ray.
  int supersampling = 3;
};

// Renders `camera` and writes its colour (sRGB PNG) to `png_path` and its z-depth (PFM, +inf
// where nothing is hit) to `depth_path`; returns the view.
RenderedView WriteView(const Scene& scene, const PinholeCamera& camera,
                       const ViewRenderOptions& options, const std::string& png_path,
                       const std::string& depth_path);

// 255 where the view shows a purely diffuse surface (no Blinn-Phong highlight: its colour is the
// same from every direction), 0 elsewhere and where nothing is hit.
ImageU8 DiffuseMask(const Scene& scene, const RenderedView& view);

// The files of a camera field dataset (section 6.1) of `rig` in `dir`: per camera NNNN.png,
// NNNN_depth.pfm and NNNN_disparity.pfm (stereo disparity towards the horizontal neighbours,
// d = f_px · baseline / z) and transforms.json naming them with the field's surface and grid;
// per held-out camera heldout/NNNN.png, NNNN_depth.pfm and NNNN_diffuse.png (DiffuseMask, the
// frame's mask_path) and heldout/transforms.json.
std::vector<std::string> FieldDatasetFiles(const CameraRig& rig, const std::string& dir);

// Renders and writes the dataset of FieldDatasetFiles; `dir` and, when the rig has held-out
// cameras, `dir`/heldout must exist. Prints progress.
void WriteFieldDataset(const Scene& scene, const CameraRig& rig, const ViewRenderOptions& options,
                       const std::string& dir);

}  // namespace rayset::scene
