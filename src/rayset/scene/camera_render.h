#pragma once

#include <cstdint>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/scene/scene.h"

namespace rayset::scene {

// A parallel (orthographic) camera in the OpenCV axes (x right, y down, looking along +z): the
// ray of pixel (x, y) starts at the camera-frame point ((x − cx) · pixel_size_m,
// (y − cy) · pixel_size_m, 0) and runs along +z.
struct ParallelCamera {
  int width = 0;
  int height = 0;
  // Side of a pixel on the image plane, in metres.
  double pixel_size_m = 0.01;
  // The principal point in continuous pixel coordinates; (width/2, height/2) is centred.
  double cx = 0;
  double cy = 0;
  Isometry3 world_from_cam = Isometry3::Identity();

  // Throws InputError for a non-positive size or pixel size, or a pose that is not rigid.
  void Check() const;
  Ray PixelRay(double x, double y) const;
};

// Ground-truth images of one camera. Depth, normal and object id come from the ray through each
// pixel centre (x + 0.5, y + 0.5); colour from that ray or, with supersampling, from several.
struct RenderedView {
  // Linear RGB radiance, 3 channels: the mean over the pixel's rays (a box filter).
  ImageF color;
  // Depth along the optical axis (camera z); for a parallel camera that is the distance along
  // the ray. +inf where nothing is hit.
  ImageF depth_z;
  // Unit world shading normal facing the camera, 3 channels; zero where nothing is hit.
  ImageF normal;
  // Scene object id, −1 where nothing is hit.
  Image<std::int32_t> object_id;
};

// The largest supersampling n: n² = 256 rays a pixel.
inline constexpr int kMaxSupersampling = 16;

// The image rows a render traces: first, first + step, first + 2 step, …; {1, 2} is the bottom
// field of an interlaced frame (row 0 on top), {0, 2} the top field.
struct RowSet {
  int first = 0;
  int step = 1;
};

// Ray traces the scene through a pinhole camera (its distortion included), in parallel over
// rows; deterministic. Shows progress (core/progress.h) labelled `progress_label` when non-empty.
// `supersampling` n in [1, kMaxSupersampling]: the colour of a pixel is the mean of n × n rays
// through the centres of an n × n grid of sub-pixels, as a real sensor integrates over the pixel's
// area (one ray per pixel aliases fine textures differently in every view); the centre ray is one
// of them for odd n. Rows that `rows` leaves out keep the values of a miss (colour 0, depth +inf,
// id −1).
RenderedView RenderPinhole(const Scene& scene, const PinholeCamera& camera,
                           const ShadingOptions& shading, const char* progress_label = "",
                           int supersampling = 1, const RowSet& rows = {});
// The same for a parallel camera.
RenderedView RenderParallel(const Scene& scene, const ParallelCamera& camera,
                            const ShadingOptions& shading, const char* progress_label = "");

}  // namespace rayset::scene
