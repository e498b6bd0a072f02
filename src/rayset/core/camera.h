#pragma once

#include <string>

#include <Eigen/Geometry>

#include "rayset/core/ray.h"

namespace rayset {

using Isometry3 = Eigen::Isometry3d;
using Mat4 = Eigen::Matrix4d;

// Pinhole intrinsics in pixels, with Zhang's radial distortion (Appendix B's κ1, κ2 are k1, k2):
// x_distorted = x_ideal (1 + k1 r² + k2 r⁴), r the radius of the ideal normalised point; plus
// OpenCV's tangential terms p1, p2, which real calibrations (OPENCV camera model) carry.
// (cx, cy) are continuous pixel coordinates: a centred principal point is (w/2, h/2).
struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0;
  double fy = 0;
  double cx = 0;
  double cy = 0;
  double k1 = 0;
  double k2 = 0;
  double p1 = 0;
  double p2 = 0;

  bool has_distortion() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0; }
  // Throws InputError unless the sizes and focal lengths are positive and finite.
  void Check() const;
};

// A pinhole camera in the OpenCV convention: x right, y down, looking along +z.
class PinholeCamera {
 public:
  PinholeCamera() = default;
  // Throws InputError when the intrinsics are invalid or `world_from_cam` is not a rigid motion
  // (its rotation must be orthonormal with determinant +1).
  PinholeCamera(const Intrinsics& intrinsics, const Isometry3& world_from_cam);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  int width() const { return intrinsics_.width; }
  int height() const { return intrinsics_.height; }
  const Isometry3& world_from_cam() const { return world_from_cam_; }
  const Isometry3& cam_from_world() const { return cam_from_world_; }
  Vec3 center() const { return world_from_cam_.translation(); }
  // The optical axis (camera +z) in world coordinates.
  Vec3 forward() const { return world_from_cam_.linear().col(2); }

  // The world ray through continuous pixel coordinates (x, y), distortion removed.
  Ray PixelRay(double x, double y) const;
  // The camera-frame direction (z = 1) through pixel (x, y), distortion removed.
  Vec3 PixelDirectionCam(double x, double y) const;
  // Projects a world point, distortion applied. Returns false for points at z <= 0 in the
  // camera; `depth_z` (optional) receives the camera-frame z.
  bool Project(const Vec3& point_world, Vec2* pixel, double* depth_z = nullptr) const;

  // Zhang's model on normalised coordinates; Undistort inverts Distort by fixed-point iteration.
  Vec2 Distort(const Vec2& ideal) const;
  Vec2 Undistort(const Vec2& distorted) const;

 private:
  Intrinsics intrinsics_;
  Isometry3 world_from_cam_ = Isometry3::Identity();
  Isometry3 cam_from_world_ = Isometry3::Identity();
};

// Conversions between camera-to-world matrices in the OpenGL/nerfstudio convention
// (x right, y up, looking along −z) and the OpenCV convention used everywhere inside rayset.
// Only the I/O code calls these.
// Throws InputError, naming `what`, when the matrix is not a rigid motion.
Isometry3 WorldFromCamCvFromGl(const Mat4& world_from_cam_gl,
                               const std::string& what = "camera-to-world matrix");
Mat4 WorldFromCamGlFromCv(const Isometry3& world_from_cam_cv);

// A rigid motion from a 4x4 matrix; throws InputError naming `what` when the matrix is not
// finite, its last row is not (0 0 0 1), or its rotation is not orthonormal with det +1.
Isometry3 RigidFromMatrix(const Mat4& matrix, const std::string& what);

// A camera at `center` looking at `target`, with image-up as close to `up_world` as possible.
Isometry3 LookAt(const Vec3& center, const Vec3& target, const Vec3& up_world);

}  // namespace rayset
