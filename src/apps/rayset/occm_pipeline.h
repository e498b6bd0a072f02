#pragma once

#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/raysets/occm.h"
#include "rayset/render/occm_renderer.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/scene.h"

namespace rayset::cli {

// Object centred concentric mosaics of a ray-traced scene (Section 4.1): where the scene module
// (which samples) meets raysets/ and render/ (which know nothing of scenes). Used by
// `rayset occm` and by the demo.

struct OccmBuildOptions {
  // N, M, V, or what derives them (Section 4.1.2).
  raysets::OccmSamplingOptions sampling;
  // Bits of the depth codes of Eq. 4-2: 8 (the thesis) or 16.
  int depth_bits = 8;
  // Each sample whose cell may hold a silhouette (its ray's hit or miss differs from one of its
  // 8 neighbours' in the mosaic) is traced with this many rays squared, evenly over the cell, for
  // its coverage (raysets::Occm); 1: point samples, as in the thesis.
  int coverage_rays = 4;
  // How much the bounding cylinder exceeds the object, as a fraction of its radius and height.
  double margin = 0.01;
  // Shading of the traced rays (the whole scene lights and shadows the object).
  scene::ShadingOptions shading;
  // Shows progress under this label when non-empty.
  std::string progress_label;

  // Throws InputError for an invalid sampling, depth width or margin.
  void Check() const;
};

// The id of the object `name_or_id` names (its name, or its index in scene.objects()); "" picks
// the scene's only mesh. Throws InputError listing the objects when there is no such object or
// "" is ambiguous.
int FindOccmObject(const scene::Scene& scene, const std::string& name_or_id);

// The number of edges of the object's mesh that belong to one triangle only, after merging
// vertices at the same position (up to 10⁻⁷ of the mesh's size): 0 for a closed mesh. Throws
// InputError when the object is not a mesh.
int CountBoundaryEdges(const scene::Scene& scene, int object_id);

// The OCCM's rayset for an object: the tightest cylinder about world z (the scene's up axis)
// around its mesh, grown by the margin, with N, M, V from the options, then grown once more so
// that radial and vertical spacings are equal (2R / N = height / V, the square cells that
// Section 4.1.2's ratio aims at, and what a parallel camera samples). Throws InputError when the
// object is not a mesh.
raysets::OccmRayset OccmRaysetForObject(const scene::Scene& scene, int object_id,
                                        const OccmBuildOptions& options);

// Samples every ray of Eq. 4-1 by ray tracing (scene::Scene::Intersect and Shade, in parallel
// over angles): a ray keeps the colour seen along its own direction, so the view-dependent
// highlights are in the mosaics; what lies outside the cylinder (floor, walls) is "no
// intersection". A silhouette sample (see `coverage_rays`) holds the fraction of its cell's rays
// that hit, their mean colour and their mean depth.
raysets::Occm BuildOccmFromScene(const scene::Scene& scene, const raysets::OccmRayset& rayset,
                                 const OccmBuildOptions& options);

// The parallel camera of the depth parallel image for angle index j (DepthParallelImage, with
// its image plane `plane_distance_m` before the axis), at `pixels_per_cell`² pixels a cell. Needs
// square cells.
scene::ParallelCamera DepthParallelCamera(const raysets::OccmRayset& rayset, int j,
                                          double plane_distance_m, int pixels_per_cell = 1);

// Section 4.1.2's turntable path: renders the M depth parallel images with the scene module's
// parallel camera (image plane just outside the cylinder, rays beyond it set to "none") and
// converts them by re-indexing. Needs square cells (as OccmRaysetForObject makes). Its samples
// are point samples (coverage 255 on every hit) whatever `coverage_rays` says.
raysets::Occm BuildOccmFromDepthParallelImages(const scene::Scene& scene,
                                               const raysets::OccmRayset& rayset,
                                               const OccmBuildOptions& options);

// An OCCM view against direct ray tracing of the same scene (the accuracy targets).
// The truth is scene::RenderPinhole at `supersampling`² rays per pixel: a pixel belongs to the
// object's silhouette when at least half of its rays hit the object, and its colour is the mean
// of those rays (linear, then sRGB), so neither image is compared with the other's aliasing.
struct OccmViewComparison {
  // PSNR over the pixels both silhouettes hold (colours where both see the object).
  double psnr_db = 0;
  // PSNR over the ray-traced silhouette, the OCCM's background where it sees nothing.
  double silhouette_psnr_db = 0;
  // Intersection over union of the silhouettes.
  double iou = 0;
  std::int64_t truth_pixels = 0;
  std::int64_t occm_pixels = 0;
  std::int64_t both_pixels = 0;
};
OccmViewComparison CompareOccmViewWithRayTracing(const scene::Scene& scene, int object_id,
                                                 const PinholeCamera& camera,
                                                 const render::OccmView& view,
                                                 const scene::ShadingOptions& shading,
                                                 int supersampling = 4);

// A turn-around path: `frames` cameras evenly spaced on a circle about the cylinder's axis,
// `distance_radii` radii from it, at `height_fraction` of the half height above mid-height
// (within ±1), looking at the axis at the same height with image-up along the axis, and a focal
// length that makes the cylinder's height at the axis fill `fill` of the image height.
struct OrbitOptions {
  int frames = 90;
  int width_px = 640;
  int height_px = 480;
  double distance_radii = 3;
  double height_fraction = 0.3;
  double fill = 0.9;
  // Throws InputError for out-of-range values.
  void Check() const;
};
std::vector<PinholeCamera> OrbitCameras(const raysets::OccmCylinder& cylinder,
                                        const OrbitOptions& options);

// Renders `cameras` and writes DIR/frame_0000.png … and, when `video_name` is non-empty,
// DIR/video_name (MP4, `fps` frames a second, OpenCV's VideoWriter). Returns the paths of the
// PNG frames. Throws InputError when a viewpoint is not valid or a file cannot be written.
std::vector<std::string> WriteOccmVideo(const raysets::Occm& occm,
                                        const std::vector<PinholeCamera>& cameras,
                                        const std::string& dir, const std::string& video_name,
                                        double fps = 30,
                                        const render::OccmRenderOptions& render_options = {});

// The demo's stage in one call: the OCCM of `object` (a name or id, as FindOccmObject takes it)
// of `scene`, written to DIR/occm.occm, and a turn-around video of it, DIR/frame_0000.png … and
// DIR/turnaround.mp4. Throws InputError for a bad object or options, or unwritable files.
struct OccmTurnaround {
  raysets::OccmSize size;
  std::string occm_path;
  std::vector<std::string> frame_paths;
  std::string video_path;
};
OccmTurnaround WriteOccmTurnaround(const scene::Scene& scene, const std::string& object,
                                   const std::string& dir, const OccmBuildOptions& build = {},
                                   const OrbitOptions& orbit = {});

}  // namespace rayset::cli
