#include "rayset/render/field_rays.h"

#include <algorithm>

namespace rayset::render {

namespace {

// Crossings up to this fraction of a cell outside the grid count as on its border. A virtual
// camera on the border (or at a reference camera) sends every ray through one point, which
// rounding in the crossing and in the fitted lattice puts on either side of the border; the
// fitted lattice of cameras written with 6 decimals is off by about 1e-5 of a cell.
constexpr double kBorderTolerance = 1e-4;

// The cell index and fraction along one grid axis of `count` points; false when outside.
bool CellAxis(double coordinate, int count, bool periodic, int* i0, int* i1, double* fraction) {
  if (count == 1) {
    // A single row or column covers half a step either side.
    *i0 = *i1 = 0;
    *fraction = 0;
    return std::abs(coordinate) <= 0.5 + kBorderTolerance;
  }
  if (periodic) {
    const double wrapped = coordinate - count * std::floor(coordinate / count);
    *i0 = std::min(int(wrapped), count - 1);
    *i1 = (*i0 + 1) % count;
    *fraction = wrapped - *i0;
    return true;
  }
  if (!(coordinate >= -kBorderTolerance && coordinate <= count - 1 + kBorderTolerance))
    return false;
  coordinate = std::clamp(coordinate, 0.0, double(count - 1));
  *i0 = std::min(int(coordinate), count - 2);
  *i1 = *i0 + 1;
  *fraction = coordinate - *i0;
  return true;
}

}  // namespace

FieldRayBuilder::FieldRayBuilder(const CameraField& field, const PinholeCamera& camera)
    : field_(field), camera_(camera) {
  projections_.reserve(field.views().size());
  for (const FieldView& view : field.views()) {
    const Intrinsics& k = view.camera.intrinsics();
    Mat3 pixel_from_cam;
    pixel_from_cam << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
    ViewProjection projection;
    projection.view = &view;
    projection.pixel_from_world = pixel_from_cam * view.camera.cam_from_world().linear();
    projection.center = view.camera.center();
    projection.disparity_scale = k.fx * field.baseline();
    projections_.push_back(projection);
  }
}

void FieldRayBuilder::Row(int y, FieldRay* rays) const {
  const int w = camera_.width();
  // Per-thread scratch rows: allocating and zeroing them per row shows in the profile.
  thread_local std::vector<Vec3> directions;
  thread_local std::vector<std::optional<raysets::SurfaceCrossing>> crossings;
  directions.resize(std::size_t(w));
  crossings.resize(std::size_t(w));
  const Mat3 world_from_cam = camera_.world_from_cam().linear();
  for (int x = 0; x < w; ++x)
    directions[x] = (world_from_cam * camera_.PixelDirectionCam(x + 0.5, y + 0.5)).normalized();
  const raysets::SupportSurface& surface = field_.surface();
  surface.IntersectMany(camera_.center(), directions.data(), w, crossings.data());
  const double focal_baseline = field_.focal_px() * field_.baseline();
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
    ray.kappa = focal_baseline / facing;
    // The camera sits at λ = −1/t along the line; it lies in front of the surface when t < 0.
    if (c.t < 0) ray.lambda_max = -1 / c.t;
    const int cols[4] = {c0, c1, c0, c1}, rows_of[4] = {r0, r0, r1, r1};
    const double weights[4] = {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv};
    for (int i = 0; i < 4; ++i) {
      // Along a single row or column the repeated grid points carry no weight: skip them.
      if ((i == 1 || i == 3) && c1 == c0) continue;
      if (i >= 2 && r1 == r0) continue;
      projections_[std::size_t(rows_of[i] * field_.columns() + cols[i])].Fill(
          ray.crossing, ray.direction, float(weights[i]), &ray.refs[ray.count++]);
    }
  }
}

const FieldRay* FieldRayBuilder::Row(int y) const {
  thread_local std::vector<FieldRay> rays;
  rays.resize(std::size_t(width()));
  Row(y, rays.data());
  return rays.data();
}

}  // namespace rayset::render
