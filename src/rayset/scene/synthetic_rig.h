#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/scene/scene.h"

namespace rayset::scene {

// How the two fields of an interlaced frame are taken: the first 1/(2 fps) before the second.
// The top field holds rows 0, 2, 4, … (row 0 on top), the bottom field rows 1, 3, 5, ….
enum class Interlacing { kNone, kTopFirst, kBottomFirst };

// Appendix B's camcorder (Sony TRV120) at 640 × 480: α, β, u0, v0 in pixels and κ1, κ2.
inline constexpr double kAppendixBFx = 796.58, kAppendixBFy = 812.23;
inline constexpr double kAppendixBCx = 321.26, kAppendixBCy = 233.78;
inline constexpr double kAppendixBK1 = -0.26722, kAppendixBK2 = 0.36963;

// A synthetic dynamic rig (section 6.5; DESIGN.md, "Dynamic rigs"): a planar grid of identical
// camcorders filming a moving scene, each started at its own time, each turned a little off
// the common viewing direction, all with Appendix B's lens distortion.
struct SyntheticRigOptions {
  // Grid columns (left to right) and rows (top to bottom).
  int cols = 3;
  int rows = 3;
  // Metres between the centres of adjacent columns and of adjacent rows.
  double spacing_x_m = 0.1;
  double spacing_y_m = 0.1;
  int width = 320;
  int height = 240;
  // Focal lengths in pixels; 0: Appendix B's scaled to the image size. The principal point is
  // Appendix B's, scaled.
  double fx = 0;
  double fy = 0;
  // Zhang's radial distortion (docs/conventions.md); Appendix B's values.
  double k1 = kAppendixBK1;
  double k2 = kAppendixBK2;
  double fps = 30;
  // Frames each camera records.
  int frames = 30;
  Interlacing interlacing = Interlacing::kNone;
  // Each camera's start time on the rig clock, in grid order (row by row, top left first);
  // they must average 0. Empty: drawn uniformly from ±max_offset_s, then shifted to average 0.
  std::vector<double> offsets_s;
  double max_offset_s = 0.3;
  // Each camera is turned about a random axis by an angle drawn uniformly from ±this.
  double max_rotation_deg = 2;
  // Seeds the offsets and rotations (the same seed gives the same rig on every platform).
  std::uint64_t seed = 1;
  // The point the grid's centre faces (along +y, the scene module's convention) and how far.
  Vec3 target = Vec3(0, 0, 0.8);
  double distance_m = 4;

  // Throws InputError naming the value and its bound.
  void Check() const;
};

struct SyntheticRigCamera {
  // [column, row].
  std::array<int, 2> grid = {0, 0};
  // Frame k is taken at k / fps + offset_s on the rig clock (the scene's time).
  double offset_s = 0;
  // The camera's turn: directions in its own frame to the rig frame, both in OpenCV axes
  // (rectification.json's `rotation`).
  Mat3 rig_from_cam = Mat3::Identity();
  // The camera in the scene's world, with the rig's intrinsics and distortion.
  PinholeCamera camera;
};

struct SyntheticRig {
  SyntheticRigOptions options;
  Intrinsics intrinsics;
  // The rig frame (DESIGN.md: origin at camera [0, 0], x toward increasing column, y up, z
  // backward, metres) in the scene's world.
  Isometry3 world_from_rig = Isometry3::Identity();
  // In grid order, row by row.
  std::vector<SyntheticRigCamera> cameras;

  // Rig-clock time of frame `frame` of camera `camera` (of its first field when interlaced).
  double FrameTime(int camera, int frame) const;
};

// The rig's cameras, offsets and rotations. Throws InputError for invalid options.
SyntheticRig MakeSyntheticRig(const SyntheticRigOptions& options);

// Frame `frame` of camera `camera` as the camera records it, in linear RGB: the scene at
// FrameTime, or when interlaced the first field's rows then and the second field's 1/(2 fps)
// later. Sets the scene's time.
ImageF RenderRigFrame(Scene* scene, const SyntheticRig& rig, int camera, int frame,
                      const ShadingOptions& shading, int supersampling);

}  // namespace rayset::scene
