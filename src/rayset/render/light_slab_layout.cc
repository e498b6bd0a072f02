#include "rayset/render/light_slab_layout.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/camera.h"
#include "rayset/core/error.h"
#include "rayset/core/limits.h"

namespace rayset::render {
namespace {

// Cell-centred samples: n samples over a side of `size`, centred on 0.
LatticeAxis CentredAxis(const char* name, int n, double size) {
  return {name, n, -0.5 * size + 0.5 * size / n, size / n, false};
}

// The centre of a plane's sampled region: the middle of its two lattice axes.
Vec3 SampledCentre(const raysets::ParametricPlane& plane, const LatticeAxis& a,
                   const LatticeAxis& b) {
  return plane.At(a.first + 0.5 * (a.count - 1) * a.step, b.first + 0.5 * (b.count - 1) * b.step);
}

}  // namespace

void LightSlabLayout::Check() const {
  CheckInput(focal_center.allFinite() && view_direction.allFinite() && up.allFinite(),
             "light slab layout: centre, view direction and up must be finite");
  CheckInput(view_direction.norm() > 0 && view_direction.normalized().cross(up).norm() > 1e-6,
             "light slab layout: the up direction must not be parallel to the view direction");
  CheckInput(std::isfinite(distance_m) && distance_m > 0,
             "light slab layout: plane distance {} m must be > 0", distance_m);
  CheckInput(std::isfinite(uv_size_m) && uv_size_m > 0 && std::isfinite(st_size_m) && st_size_m > 0,
             "light slab layout: plane sizes {} m and {} m must be > 0", uv_size_m, st_size_m);
  CheckInput(std::max({distance_m, uv_size_m, st_size_m, focal_center.cwiseAbs().maxCoeff()}) <=
                 kMaxSceneNumber,
             "light slab layout: plane distance {} m, sizes {} m and {} m and centre must lie "
             "within the limit of {:g} m",
             distance_m, uv_size_m, st_size_m, kMaxSceneNumber);
  CheckInput(uv_samples >= 1 && st_samples >= 1,
             "light slab layout: {} camera-plane and {} focal-plane samples, need >= 1 each",
             uv_samples, st_samples);
}

raysets::LightSlab MakeLightSlab(const LightSlabLayout& layout) {
  layout.Check();
  const Vec3 forward = layout.view_direction.normalized();
  const Vec3 right = forward.cross(layout.up).normalized();
  const Vec3 down = forward.cross(right);
  const raysets::ParametricPlane st{layout.focal_center, right, down};
  const raysets::ParametricPlane uv{layout.focal_center - layout.distance_m * forward, right, down};
  return raysets::LightSlab(uv, st,
                            Lattice({CentredAxis("u", layout.uv_samples, layout.uv_size_m),
                                     CentredAxis("v", layout.uv_samples, layout.uv_size_m),
                                     CentredAxis("s", layout.st_samples, layout.st_size_m),
                                     CentredAxis("t", layout.st_samples, layout.st_size_m)}));
}

PinholeCamera SlabCentreCamera(const raysets::LightSlab& slab, int width, int height) {
  CheckInput(width >= 1 && height >= 1, "camera size {}x{} must be at least 1x1", width, height);
  const Lattice& lattice = slab.lattice();
  const Vec3 eye = SampledCentre(slab.uv_plane(), lattice.axis(0), lattice.axis(1));
  const Vec3 target = SampledCentre(slab.st_plane(), lattice.axis(2), lattice.axis(3));
  const Vec3 up = -slab.st_plane().b_axis;
  const double half_width =
      0.5 * lattice.axis(2).count * std::abs(lattice.axis(2).step) * slab.st_plane().a_axis.norm();
  Intrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = intrinsics.fy = 0.5 * width * (target - eye).norm() / half_width;
  intrinsics.cx = 0.5 * width;
  intrinsics.cy = 0.5 * height;
  return PinholeCamera(intrinsics, LookAt(eye, target, up));
}

}  // namespace rayset::render
