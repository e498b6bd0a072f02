#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rayset/core/camera.h"

namespace rayset {

// The support surface a camera field declares in the top-level `rayset` block of its
// transforms.json (DESIGN.md, "Formats").
struct FieldSurfaceSpec {
  enum class Kind { kPlane, kCylinder };
  Kind kind = Kind::kPlane;
  // Cylinder only: a point on the axis, its direction, the radius, and where cameras face.
  Vec3 axis_point = Vec3::Zero();
  Vec3 axis_direction = Vec3::UnitZ();
  double radius = 0;
  bool facing_inward = true;
};

// One frame of a transforms.json.
struct CameraFrame {
  // `file_path` as written in the file (relative to the file's folder), and resolved against it.
  std::string file_path;
  std::string image_path;
  PinholeCamera camera;
  // The per-frame `rayset` block: grid cell [col, row] and an optional disparity map, resolved.
  std::optional<std::array<int, 2>> grid;
  std::string disparity_path;
  // nerfstudio's `mask_path`, resolved: an 8-bit image of the frame's size, non-zero where the
  // frame's pixels count (evaluations score only those). Empty when the frame has none.
  std::string mask_path;
  // The frame's `time` key: when the view is wanted, in seconds on a rig's clock (DESIGN.md,
  // "Dynamic rigs"); absent for views of a still scene.
  std::optional<double> time_s;
};

// A camera set in the nerfstudio / instant-ngp convention: top-level intrinsics
// (w h fl_x fl_y cx cy, or camera_angle_x; camera_model OPENCV with k1 k2 p1 p2) that frames may
// override, and per frame a camera-to-world matrix in the OpenGL convention, converted to the
// OpenCV convention on reading and back on writing. Unknown keys are ignored.
struct CameraSet {
  // The folder the file's relative paths resolve from.
  std::string base_dir;
  Intrinsics intrinsics;
  std::optional<FieldSurfaceSpec> field;
  std::vector<CameraFrame> frames;
};

// Reads a transforms.json. Intrinsics missing from the file come from `fallback` when given
// (a CAMS.json takes the field's); otherwise they are an error. Throws InputError naming the
// file and the problem for a missing file, malformed JSON, missing keys, or invalid cameras.
CameraSet ReadTransforms(const std::string& path, const Intrinsics* fallback = nullptr);

// Writes `set` to `path`; frames' `file_path`, `mask_path` and `disparity_path` are written
// relative to the file's folder when they lie below it. Intrinsics that differ from the top
// level are written per frame.
void WriteTransforms(const std::string& path, const CameraSet& set);

}  // namespace rayset
