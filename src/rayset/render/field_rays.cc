#include "rayset/render/field_rays.h"

#include <algorithm>

namespace rayset {

namespace {

// The cell index and fraction along one grid axis of `count` points; false when outside.
bool CellAxis(double coordinate, int count, bool periodic, int* i0, int* i1, double* fraction) {
  if (count == 1) {
    // A single row or column covers half a step either side.
    *i0 = *i1 = 0;
    *fraction = 0;
    return std::abs(coordinate) <= 0.5;
  }
  if (periodic) {
    const double wrapped = coordinate - count * std::floor(coordinate / count);
    *i0 = std::min(int(wrapped), count - 1);
    *i1 = (*i0 + 1) % count;
    *fraction = wrapped - *i0;
    return true;
  }
  if (!(coordinate >= 0 && coordinate <= count - 1)) return false;
  *i0 = std::min(int(coordinate), count - 2);
  *i1 = *i0 + 1;
  *fraction = coordinate - *i0;
  return true;
}

}  // namespace

FieldRayBuilder::FieldRayBuilder(const CameraField& field, const PinholeCamera& camera)
    : field_(field), camera_(camera) {}

FieldRayReference FieldRayBuilder::Reference(const FieldView& view, const Vec3& crossing,
                                             const Vec3& direction, double baseline, float weight) {
  // X(λ) = C + d̂/λ, so λ · X_cam = λ (R (C − C_u)) + R d̂ = λ A + B: the projection is linear
  // in homogeneous coordinates.
  const Intrinsics& k = view.camera.intrinsics();
  const Mat3 r = view.camera.cam_from_world().linear();
  const Vec3 a = r * (crossing - view.camera.center());
  const Vec3 b = r * direction;
  FieldRayReference ref;
  ref.view = &view;
  ref.weight = weight;
  ref.ax = k.fx * a.x() + k.cx * a.z();
  ref.ay = k.fy * a.y() + k.cy * a.z();
  ref.az = a.z();
  ref.bx = k.fx * b.x() + k.cx * b.z();
  ref.by = k.fy * b.y() + k.cy * b.z();
  ref.bz = b.z();
  ref.disparity_scale = k.fx * baseline;
  return ref;
}

void FieldRayBuilder::Row(int y, FieldRay* rays) const {
  const int w = camera_.width();
  std::vector<Vec3> directions(w);
  const Mat3 world_from_cam = camera_.world_from_cam().linear();
  for (int x = 0; x < w; ++x)
    directions[x] = (world_from_cam * camera_.PixelDirectionCam(x + 0.5, y + 0.5)).normalized();
  std::vector<std::optional<raysets::SurfaceCrossing>> crossings(w);
  const raysets::SupportSurface& surface = field_.surface();
  surface.IntersectMany(camera_.center(), directions.data(), w, crossings.data());
  const double baseline = field_.baseline(), focal = field_.focal_px();
  for (int x = 0; x < w; ++x) {
    FieldRay& ray = rays[x];
    // Only what a ray outside the field reads is reset: zeroing whole rays costs more than
    // building them.
    ray.in_field = false;
    ray.count = 0;
    ray.lambda_max = std::numeric_limits<double>::infinity();
    if (!crossings[x]) continue;
    const raysets::SurfaceCrossing& c = *crossings[x];
    int c0, c1, r0, r1;
    double fu, fv;
    if (!CellAxis(c.u, field_.columns(), surface.periodic_columns(), &c0, &c1, &fu) ||
        !CellAxis(c.v, field_.rows(), false, &r0, &r1, &fv))
      continue;
    const double facing = directions[x].dot(c.normal);
    if (facing <= 1e-9) continue;
    ray.in_field = true;
    ray.u = c.u;
    ray.v = c.v;
    ray.direction = directions[x];
    ray.crossing = camera_.center() + c.t * directions[x];
    ray.kappa = focal * baseline / facing;
    // The camera sits at λ = −1/t along the line; it lies in front of the surface when t < 0.
    if (c.t < 0) ray.lambda_max = -1 / c.t;
    const int cols[4] = {c0, c1, c0, c1}, rows_of[4] = {r0, r0, r1, r1};
    const double weights[4] = {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv};
    for (int i = 0; i < 4; ++i) {
      // Along a single row or column the repeated grid points carry no weight: skip them.
      if ((i == 1 || i == 3) && c1 == c0) continue;
      if (i >= 2 && r1 == r0) continue;
      ray.refs[ray.count++] = Reference(field_.view(cols[i], rows_of[i]), ray.crossing,
                                        ray.direction, baseline, float(weights[i]));
    }
  }
}

const FieldRay* FieldRayBuilder::Row(int y) const {
  thread_local std::vector<FieldRay> rays;
  rays.resize(std::size_t(width()));
  Row(y, rays.data());
  return rays.data();
}

}  // namespace rayset
