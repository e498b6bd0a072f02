#pragma once

#include <array>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/io/transforms.h"

namespace rayset::scene {

// The layout of a ground-truth camera field (section 6.1): a grid of identical pinhole cameras on
// a support surface, facing along its normal, in the module's convention (z up; the centre of the
// grid at target − distance · ŷ looking along +y, image right = +x, image down = −z).
struct CameraRigOptions {
  enum class Surface { kPlane, kCylinder };
  // Eq. 6-2 (plane y = target.y − distance) or Eq. 6-3 (a cylinder about a vertical axis).
  Surface surface = Surface::kPlane;
  // Cylinder only: cameras face the axis (k = 1 in Eq. 6-3, sampling the object inside) or away
  // from it (k = 0, sampling the environment).
  bool inward = true;
  // Cylinder only: its radius in metres; 0 means `distance_m`. Inward, the axis passes through
  // the target; outward, it stands radius_m behind the centre camera.
  double radius_m = 0;
  // Grid columns (left to right in the images) and rows (top to bottom).
  int cols = 4;
  int rows = 4;
  // Distance between neighbouring cameras in metres: the stereo baseline of a plane's columns,
  // the arc length between a cylinder's columns, and the vertical step of rows on both.
  double spacing_m = 0.1;
  // Image size in pixels and focal length in pixels (principal point centred).
  int width = 320;
  int height = 240;
  double focal_px = 280;
  // The point the grid centres on and the distance of the grid in front of it.
  Vec3 target = Vec3::Zero();
  double distance_m = 4;

  // Throws InputError for a grid below 1x1, a non-positive spacing, size, focal length, distance
  // or a negative radius.
  void Check() const;
};

// Cameras of a rig; `heldout` are the in-between cameras at the centres of the grid's cells
// (with a single row or column: midway between neighbours), never part of the field, for
// evaluating view synthesis against ground truth.
struct CameraRig {
  FieldSurfaceSpec surface;
  std::vector<PinholeCamera> cameras;
  std::vector<std::array<int, 2>> grid;  // [col, row] of each camera
  std::vector<PinholeCamera> heldout;
  // Distance between horizontally adjacent cameras: the baseline of stereo disparity
  // d = f_px · baseline / z (the chord between them on a cylinder).
  double baseline_m = 0;
};

CameraRig MakeCameraRig(const CameraRigOptions& options);

}  // namespace rayset::scene
