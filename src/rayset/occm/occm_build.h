#pragma once

#include <string>

#include "rayset/raysets/occm.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/scene.h"

namespace rayset::occm {

// Object centred concentric mosaics of a ray-traced scene (Section 4.1): where the scene module
// (which samples) meets raysets/ (which knows nothing of scenes).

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

// The parallel camera of the depth parallel image for angle index j (raysets::DepthParallelImage
// of raysets/occm_depth_parallel.h, with its image plane `plane_distance_m` before the axis), at
// `pixels_per_cell`² pixels a cell. Needs square cells.
scene::ParallelCamera DepthParallelCamera(const raysets::OccmRayset& rayset, int j,
                                          double plane_distance_m, int pixels_per_cell = 1);

// Section 4.1.2's turntable path: renders the M depth parallel images with the scene module's
// parallel camera (image plane just outside the cylinder, rays beyond it set to "none") and
// converts them by re-indexing. Needs square cells (as OccmRaysetForObject makes). Its samples
// are point samples (coverage 255 on every hit) whatever `coverage_rays` says.
raysets::Occm BuildOccmFromDepthParallelImages(const scene::Scene& scene,
                                               const raysets::OccmRayset& rayset,
                                               const OccmBuildOptions& options);

}  // namespace rayset::occm
