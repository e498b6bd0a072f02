#include "rayset/core/camera.h"

#include <cmath>
#include <string>

#include "rayset/core/error.h"
#include "rayset/core/limits.h"

namespace rayset {

void Intrinsics::Check() const {
  CheckImageSize(width, height, "camera");
  CheckInput(std::isfinite(fx) && std::isfinite(fy) && fx > 0 && fy > 0,
             "focal lengths fx={} fy={} must be positive", fx, fy);
  CheckInput(std::isfinite(cx) && std::isfinite(cy), "principal point ({}, {}) must be finite", cx,
             cy);
  CheckInput(std::isfinite(k1) && std::isfinite(k2) && std::isfinite(p1) && std::isfinite(p2),
             "distortion k1={} k2={} p1={} p2={} must be finite", k1, k2, p1, p2);
}

Isometry3 RigidFromMatrix(const Mat4& matrix, const std::string& what) {
  CheckInput(matrix.allFinite(), "{}: transform has non-finite entries", what);
  CheckInput((matrix.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() < 1e-9,
             "{}: transform's last row is not (0 0 0 1)", what);
  const Mat3 rotation = matrix.topLeftCorner<3, 3>();
  const double orthonormality = (rotation.transpose() * rotation - Mat3::Identity()).norm();
  CheckInput(orthonormality < 1e-4 && rotation.determinant() > 0,
             "{}: transform is not a rigid motion (|RᵀR − I| = {:.3g}, det = {:.3g})", what,
             orthonormality, rotation.determinant());
  Isometry3 rigid = Isometry3::Identity();
  // Re-orthonormalise so that small rounding in files does not accumulate.
  const Eigen::JacobiSVD<Mat3> svd(rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
  rigid.linear() = svd.matrixU() * svd.matrixV().transpose();
  rigid.translation() = matrix.topRightCorner<3, 1>();
  return rigid;
}

PinholeCamera::PinholeCamera(const Intrinsics& intrinsics, const Isometry3& world_from_cam)
    : intrinsics_(intrinsics) {
  intrinsics_.Check();
  world_from_cam_ = RigidFromMatrix(world_from_cam.matrix(), "camera");
  const Vec3 centre = world_from_cam_.translation();
  CheckInput(centre.cwiseAbs().maxCoeff() <= kMaxSceneNumber,
             "camera: centre ({}, {}, {}) lies beyond the limit of ±{:g} m", centre.x(), centre.y(),
             centre.z(), kMaxSceneNumber);
  cam_from_world_ = world_from_cam_.inverse();
}

Vec2 PinholeCamera::Distort(const Vec2& ideal) const {
  const double x = ideal.x(), y = ideal.y(), r2 = ideal.squaredNorm();
  const double radial = 1 + intrinsics_.k1 * r2 + intrinsics_.k2 * r2 * r2;
  const double p1 = intrinsics_.p1, p2 = intrinsics_.p2;
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
          y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

Vec2 PinholeCamera::Undistort(const Vec2& distorted) const {
  if (!intrinsics_.has_distortion()) return distorted;
  // Fixed point of ideal = distorted − (Distort(ideal) − ideal), as OpenCV's undistortPoints.
  Vec2 ideal = distorted;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Vec2 next = ideal - (Distort(ideal) - distorted);
    if ((next - ideal).squaredNorm() < 1e-26) return next;
    ideal = next;
  }
  return ideal;
}

Vec3 PinholeCamera::PixelDirectionCam(double x, double y) const {
  const Vec2 distorted((x - intrinsics_.cx) / intrinsics_.fx,
                       (y - intrinsics_.cy) / intrinsics_.fy);
  const Vec2 ideal = Undistort(distorted);
  return {ideal.x(), ideal.y(), 1.0};
}

Ray PinholeCamera::PixelRay(double x, double y) const {
  return Ray(center(), world_from_cam_.linear() * PixelDirectionCam(x, y));
}

bool PinholeCamera::Project(const Vec3& point_world, Vec2* pixel, double* depth_z) const {
  const Vec3 p = cam_from_world_ * point_world;
  if (depth_z != nullptr) *depth_z = p.z();
  if (p.z() <= 0) return false;
  const Vec2 distorted = Distort(Vec2(p.x() / p.z(), p.y() / p.z()));
  *pixel = {intrinsics_.fx * distorted.x() + intrinsics_.cx,
            intrinsics_.fy * distorted.y() + intrinsics_.cy};
  return true;
}

namespace {
// Flipping the camera's y and z axes maps the OpenGL camera frame onto the OpenCV one; the
// flip is its own inverse.
Mat4 AxisFlipYZ() { return Eigen::Vector4d(1, -1, -1, 1).asDiagonal(); }
}  // namespace

Isometry3 WorldFromCamCvFromGl(const Mat4& world_from_cam_gl, const std::string& what) {
  return RigidFromMatrix(world_from_cam_gl * AxisFlipYZ(), what);
}

Mat4 WorldFromCamGlFromCv(const Isometry3& world_from_cam_cv) {
  return world_from_cam_cv.matrix() * AxisFlipYZ();
}

Isometry3 LookAt(const Vec3& center, const Vec3& target, const Vec3& up_world) {
  const Vec3 forward = (target - center).normalized();
  CheckInput(forward.allFinite(), "look-at target equals the camera centre");
  Vec3 right = forward.cross(up_world);
  CheckInput(right.norm() > 1e-9, "look-at direction is parallel to the up vector");
  right.normalize();
  const Vec3 down = forward.cross(right);
  Isometry3 world_from_cam = Isometry3::Identity();
  world_from_cam.linear().col(0) = right;
  world_from_cam.linear().col(1) = down;
  world_from_cam.linear().col(2) = forward;
  world_from_cam.translation() = center;
  return world_from_cam;
}

}  // namespace rayset
