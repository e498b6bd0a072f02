#include "rayset/scene/camera_rig.h"

#include <cmath>
#include <cstdint>
#include <numbers>

#include "rayset/core/error.h"
#include "rayset/core/limits.h"

namespace rayset::scene {

void CameraRigOptions::Check() const {
  CheckInput(cols >= 1 && rows >= 1, "camera grid {}x{} must have at least one camera", cols, rows);
  CheckInput(std::int64_t{cols} * rows <= kMaxCameras,
             "camera grid {}x{} exceeds the limit of {} cameras", cols, rows, kMaxCameras);
  CheckInput(std::isfinite(spacing_m) && spacing_m > 0, "camera spacing {} must be positive",
             spacing_m);
  CheckImageSize(width, height, "camera rig");
  CheckInput(std::isfinite(focal_px) && focal_px > 0, "focal length {} px must be positive",
             focal_px);
  CheckInput(std::isfinite(distance_m) && distance_m > 0, "camera distance {} must be positive",
             distance_m);
  CheckInput(std::isfinite(radius_m) && radius_m >= 0, "cylinder radius {} must be >= 0", radius_m);
  CheckInput(target.allFinite(), "view target must be finite");
  if (surface == Surface::kCylinder) {
    const double radius = radius_m > 0 ? radius_m : distance_m;
    CheckInput(spacing_m * (cols - 1) < 2 * std::numbers::pi * radius,
               "{} columns {} m apart do not fit on a cylinder of radius {} m", cols, spacing_m,
               radius);
  }
}

CameraRig MakeCameraRig(const CameraRigOptions& options) {
  options.Check();
  Intrinsics intrinsics;
  intrinsics.width = options.width;
  intrinsics.height = options.height;
  intrinsics.fx = intrinsics.fy = options.focal_px;
  intrinsics.cx = options.width / 2.0;
  intrinsics.cy = options.height / 2.0;

  CameraRig rig;
  const Vec3 center_camera = options.target - options.distance_m * Vec3::UnitY();
  const double radius = options.radius_m > 0 ? options.radius_m : options.distance_m;
  const double step_rad = options.spacing_m / radius;
  if (options.surface == CameraRigOptions::Surface::kPlane) {
    rig.surface.kind = FieldSurfaceSpec::Kind::kPlane;
    rig.baseline_m = options.spacing_m;
  } else {
    rig.surface.kind = FieldSurfaceSpec::Kind::kCylinder;
    rig.surface.axis_point = options.inward
                                 ? Vec3(options.target.x(), options.target.y(), 0)
                                 : Vec3(center_camera.x(), center_camera.y() - radius, 0);
    rig.surface.axis_direction = Vec3::UnitZ();
    rig.surface.radius = radius;
    rig.surface.facing_inward = options.inward;
    rig.baseline_m = 2 * radius * std::sin(step_rad / 2);
  }

  // The camera at continuous grid coordinates (col, row); (0, 0) is the top-left camera.
  const auto camera_at = [&](double col, double row) {
    const double right = col - (options.cols - 1) / 2.0;
    const double up = (options.rows - 1) / 2.0 - row;
    const double z = center_camera.z() + up * options.spacing_m;
    if (options.surface == CameraRigOptions::Surface::kPlane) {
      const Vec3 center = center_camera + right * options.spacing_m * Vec3::UnitX() +
                          up * options.spacing_m * Vec3::UnitZ();
      return PinholeCamera(intrinsics, LookAt(center, center + Vec3::UnitY(), Vec3::UnitZ()));
    }
    // Eq. 6-3: centre C + R (cos u, sin u) at height v, looking along θ = u + kπ. The centre
    // column looks along +y; columns step to the image's right, which is +u facing inward and
    // −u facing outward.
    const double u = options.inward ? -std::numbers::pi / 2 + right * step_rad
                                    : std::numbers::pi / 2 - right * step_rad;
    const Vec3 radial(std::cos(u), std::sin(u), 0);
    const Vec3 center =
        Vec3(rig.surface.axis_point.x(), rig.surface.axis_point.y(), z) + radius * radial;
    const Vec3 forward = options.inward ? Vec3(-radial) : radial;
    return PinholeCamera(intrinsics, LookAt(center, center + forward, Vec3::UnitZ()));
  };

  for (int row = 0; row < options.rows; ++row) {
    for (int col = 0; col < options.cols; ++col) {
      rig.cameras.push_back(camera_at(col, row));
      rig.grid.push_back({col, row});
    }
  }
  // Held-out cameras midway between neighbours in each direction the grid extends.
  const int heldout_cols = std::max(1, options.cols - 1);
  const int heldout_rows = std::max(1, options.rows - 1);
  const double col_offset = options.cols > 1 ? 0.5 : 0.0;
  const double row_offset = options.rows > 1 ? 0.5 : 0.0;
  if (options.cols > 1 || options.rows > 1) {
    for (int row = 0; row < heldout_rows; ++row)
      for (int col = 0; col < heldout_cols; ++col)
        rig.heldout.push_back(camera_at(col + col_offset, row + row_offset));
  }
  return rig;
}

}  // namespace rayset::scene
