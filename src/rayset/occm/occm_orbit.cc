#include "rayset/occm/occm_orbit.h"

#include <cmath>
#include <numbers>

#include "rayset/core/error.h"

namespace rayset::occm {

void OrbitOptions::Check() const {
  CheckInput(frames >= 1, "orbit frames {} must be at least 1", frames);
  CheckInput(width_px > 0 && height_px > 0, "orbit image size {}x{} must be positive", width_px,
             height_px);
  CheckInput(std::isfinite(distance_radii) && distance_radii > 1,
             "orbit distance {} radii must be above 1 (outside the cylinder)", distance_radii);
  CheckInput(std::isfinite(height_fraction) && std::abs(height_fraction) <= 1,
             "orbit height {} must lie within ±1 of the half height", height_fraction);
  CheckInput(std::isfinite(fill) && fill > 0, "orbit fill {} must be positive", fill);
}

std::vector<PinholeCamera> OrbitCameras(const raysets::OccmCylinder& cylinder,
                                        const OrbitOptions& options) {
  options.Check();
  const double distance = options.distance_radii * cylinder.radius_m;
  const double z = options.height_fraction * cylinder.height_m / 2;
  // The cylinder's height, seen at the axis's distance, spans `fill` of the image (and the height
  // offset twice, so the view looking level still holds the whole height).
  Intrinsics k;
  k.width = options.width_px;
  k.height = options.height_px;
  k.fx = k.fy = options.fill * options.height_px * distance / (cylinder.height_m + 2 * std::abs(z));
  k.cx = k.width / 2.0;
  k.cy = k.height / 2.0;
  const Isometry3& frame = cylinder.world_from_cylinder;
  std::vector<PinholeCamera> cameras;
  for (int f = 0; f < options.frames; ++f) {
    const double angle = 2 * std::numbers::pi * f / options.frames;
    const Vec3 center = frame * Vec3(distance * std::cos(angle), distance * std::sin(angle), z);
    const Vec3 target = frame * Vec3(0, 0, z);
    cameras.emplace_back(k, LookAt(center, target, frame.linear().col(2)));
  }
  return cameras;
}

}  // namespace rayset::occm
