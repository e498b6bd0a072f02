#include "rayset/spiral/photo_rig.h"

#include <cmath>
#include <numbers>
#include <random>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/progress.h"
#include "rayset/scene/camera_render.h"

namespace rayset::spiral {

void PhotoRigOptions::Check() const {
  CheckInput(count > 0 && width > 0 && height > 0 && distance_factor > 1,
             "photo rig: {} photos of {}x{} at {} radii need positive sizes and a factor > 1",
             count, width, height, distance_factor);
}

std::vector<PinholeCamera> CamerasAround(const scene::Bounds3& bounds,
                                         const PhotoRigOptions& options) {
  options.Check();
  const Vec3 centre = bounds.center();
  const double radius = 0.5 * bounds.diagonal().norm();
  const double distance = options.distance_factor * radius;
  // The bounding sphere's half-angle, with 5 % room.
  const double half_angle = 1.05 * std::asin(1 / options.distance_factor);
  Intrinsics intrinsics;
  intrinsics.width = options.width;
  intrinsics.height = options.height;
  intrinsics.fx = intrinsics.fy =
      0.5 * std::min(options.width, options.height) / std::tan(half_angle);
  intrinsics.cx = 0.5 * options.width;
  intrinsics.cy = 0.5 * options.height;
  std::vector<PinholeCamera> cameras;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < options.count; ++i) {
    const double z = 1 - (2 * i + 1.0) / options.count;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    const Vec3 direction(r * std::cos(golden * i), r * std::sin(golden * i), z);
    const Vec3 up = std::abs(z) > 0.99 ? Vec3::UnitY() : Vec3::UnitZ();
    const Vec3 position = centre + distance * direction;
    cameras.emplace_back(intrinsics, LookAt(position, centre, up));
  }
  return cameras;
}

std::vector<Photo> RenderPhotosAround(const scene::Scene& scene, const PhotoRigOptions& options) {
  std::vector<Photo> photos;
  const scene::ShadingOptions shading;
  Progress progress("spiral: photos", options.count);
  for (const PinholeCamera& camera : CamerasAround(scene.bounds(), options)) {
    const scene::RenderedView view = scene::RenderPinhole(scene, camera, shading);
    photos.push_back({camera, LinearToSrgb8(view.color)});
    progress.Advance();
  }
  return photos;
}

std::vector<PinholeCamera> HeldOutCameras(const scene::Bounds3& bounds, int count, int size_px,
                                          unsigned seed) {
  CheckInput(count > 0 && size_px > 0, "held-out views: {} views of {} px must be positive", count,
             size_px);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const Vec3 centre = bounds.center();
  const double radius = 0.5 * bounds.diagonal().norm();
  Intrinsics intrinsics;
  intrinsics.width = intrinsics.height = size_px;
  intrinsics.fx = intrinsics.fy = 0.5 * size_px / std::tan(1.1 * std::asin(1 / 2.5));
  intrinsics.cx = intrinsics.cy = 0.5 * size_px;
  std::vector<PinholeCamera> cameras;
  for (int i = 0; i < count; ++i) {
    const Vec3 d = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    cameras.emplace_back(intrinsics,
                         LookAt(centre + 2.5 * radius * d, centre,
                                std::abs(d.z()) > 0.99 ? Vec3::UnitY() : Vec3::UnitZ()));
  }
  return cameras;
}

}  // namespace rayset::spiral
