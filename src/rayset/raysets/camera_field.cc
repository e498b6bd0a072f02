#include "rayset/raysets/camera_field.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/json_fields.h"
#include "rayset/raysets/perspective.h"

namespace rayset::raysets {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

Mat3 ReadMat3(const nlohmann::json& json, const char* key, const std::string& what) {
  CheckInput(json.contains(key) && json[key].is_array() && json[key].size() == 3,
             "{}: '{}' must be 3 rows of 3 numbers", what, key);
  Mat3 m;
  for (int r = 0; r < 3; ++r) {
    const nlohmann::json& row = json[key][r];
    CheckInput(row.is_array() && row.size() == 3, "{}: '{}' must be 3 rows of 3 numbers", what,
               key);
    for (int c = 0; c < 3; ++c) {
      CheckInput(row[c].is_number(), "{}: '{}' must be 3 rows of 3 numbers", what, key);
      m(r, c) = row[c].get<double>();
    }
  }
  return m;
}

nlohmann::json Mat3ToJson(const Mat3& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

void CheckRotation(const Mat3& r, const std::string& what) {
  CheckInput(
      r.allFinite() && (r.transpose() * r - Mat3::Identity()).norm() < 1e-6 && r.determinant() > 0,
      "{}: camera frame is not a rotation", what);
}

}  // namespace

void SupportSurface::IntersectMany(const Vec3& origin, const Vec3* directions, int count,
                                   std::optional<SurfaceCrossing>* out) const {
  for (int i = 0; i < count; ++i) out[i] = Intersect(origin, directions[i]);
}

// ---------------------------------------------------------------------------------------------
// Eq. 6-2: the planar camera field.

PlanarSurface::PlanarSurface(const Vec3& origin, const Vec3& column_step, const Vec3& row_step,
                             const Mat3& camera_rotation)
    : origin_(origin), column_step_(column_step), row_step_(row_step), rotation_(camera_rotation) {
  const std::string what = "planar camera field";
  CheckInput(origin.allFinite() && column_step.allFinite() && row_step.allFinite(),
             "{}: origin and steps must be finite", what);
  const Vec3 normal = column_step.cross(row_step);
  CheckInput(normal.norm() > 1e-12 * column_step.squaredNorm() && normal.norm() > 0,
             "{}: column and row steps must be independent", what);
  CheckRotation(camera_rotation, what);
  CheckInput(std::abs(std::abs(normal.normalized().dot(camera_rotation.col(2))) - 1) < 1e-6,
             "{}: the cameras' viewing direction must be the plane's normal", what);
  // (u, v) from the normal equations of offset = u · column_step + v · row_step.
  const double aa = column_step.dot(column_step), ab = column_step.dot(row_step),
               bb = row_step.dot(row_step), det = aa * bb - ab * ab;
  u_row_ = (bb * column_step - ab * row_step) / det;
  v_row_ = (aa * row_step - ab * column_step) / det;
}

Vec3 PlanarSurface::Point(double u, double v) const {
  return origin_ + u * column_step_ + v * row_step_;
}

std::optional<SurfaceCrossing> PlanarSurface::Intersect(const Vec3& origin,
                                                        const Vec3& direction) const {
  const Vec3 normal = rotation_.col(2);
  const double along = normal.dot(direction);
  if (along <= 1e-12 * direction.norm()) return std::nullopt;
  SurfaceCrossing crossing;
  crossing.t = normal.dot(origin_ - origin) / along;
  const Vec3 offset = origin + crossing.t * direction - origin_;
  crossing.u = u_row_.dot(offset);
  crossing.v = v_row_.dot(offset);
  crossing.normal = normal;
  return crossing;
}

nlohmann::json PlanarSurface::ToJson() const {
  return {{"surface", "plane"},
          {"origin", Vec3ToJson(origin_)},
          {"column_step", Vec3ToJson(column_step_)},
          {"row_step", Vec3ToJson(row_step_)},
          {"camera_rotation", Mat3ToJson(rotation_)}};
}

PlanarSurface PlanarSurface::FromJson(const nlohmann::json& json) {
  const std::string what = "planar camera field";
  return PlanarSurface(ReadVec3(json, "origin", what), ReadVec3(json, "column_step", what),
                       ReadVec3(json, "row_step", what), ReadMat3(json, "camera_rotation", what));
}

std::string PlanarSurface::Describe() const {
  const Vec3 n = rotation_.col(2);
  return fmt::format(
      "plane through ({:.4g}, {:.4g}, {:.4g}), normal ({:.3f}, {:.3f}, {:.3f}), column step "
      "{:.4g}, row step {:.4g}",
      origin_.x(), origin_.y(), origin_.z(), n.x(), n.y(), n.z(), column_step_.norm(),
      row_step_.norm());
}

// ---------------------------------------------------------------------------------------------
// Eq. 6-3: the cylindrical camera field.

CylindricalSurface::CylindricalSurface(const Params& params) : p_(params) {
  const std::string what = "cylindrical camera field";
  CheckInput(p_.axis_point.allFinite() && std::abs(p_.axis.norm() - 1) < 1e-9 &&
                 std::abs(p_.reference.norm() - 1) < 1e-9 &&
                 std::abs(p_.axis.dot(p_.reference)) < 1e-9,
             "{}: axis and reference direction must be unit and perpendicular", what);
  CheckInput(std::isfinite(p_.radius) && p_.radius > 0, "{}: radius {} must be positive", what,
             p_.radius);
  CheckInput(std::isfinite(p_.dtheta_rad) && p_.dtheta_rad != 0 && std::isfinite(p_.dh) &&
                 p_.dh != 0 && std::isfinite(p_.theta0_rad) && std::isfinite(p_.h0),
             "{}: angle step {} and height step {} must be finite and non-zero", what,
             p_.dtheta_rad, p_.dh);
  CheckInput(p_.down_sign == 1 || p_.down_sign == -1, "{}: down_sign must be ±1", what);
  binormal_ = p_.axis.cross(p_.reference);
  periodic_ = p_.columns > 0 && std::abs(p_.columns * std::abs(p_.dtheta_rad) - kTwoPi) < 1e-6;
}

Vec3 CylindricalSurface::Radial(double theta_rad) const {
  return std::cos(theta_rad) * p_.reference + std::sin(theta_rad) * binormal_;
}

Vec3 CylindricalSurface::Point(double u, double v) const {
  return p_.axis_point + (p_.h0 + v * p_.dh) * p_.axis +
         p_.radius * Radial(p_.theta0_rad + u * p_.dtheta_rad);
}

Mat3 CylindricalSurface::CameraRotation(double u, double) const {
  // Eq. 6-3: θ = u + arctan(s / f) + kπ: the viewing direction is the outward radial direction,
  // turned by π for inward cameras (k = 1).
  const Vec3 radial = Radial(p_.theta0_rad + u * p_.dtheta_rad);
  const Vec3 forward = p_.inward ? -radial : radial;
  const Vec3 down = p_.down_sign * p_.axis;
  Mat3 r;
  r.col(0) = down.cross(forward);
  r.col(1) = down;
  r.col(2) = forward;
  return r;
}

std::optional<SurfaceCrossing> CylindricalSurface::Intersect(const Vec3& origin,
                                                             const Vec3& direction) const {
  // |(o + t d) projected off the axis| = R: a t² + b t + c = 0.
  const Vec3 o = origin - p_.axis_point;
  const Vec3 o_perp = o - o.dot(p_.axis) * p_.axis;
  const Vec3 d_perp = direction - direction.dot(p_.axis) * p_.axis;
  const double a = d_perp.squaredNorm();
  if (a <= 1e-18 * direction.squaredNorm()) return std::nullopt;
  const double b = 2 * o_perp.dot(d_perp), c = o_perp.squaredNorm() - p_.radius * p_.radius;
  const double discriminant = b * b - 4 * a * c;
  if (discriminant <= 0) return std::nullopt;
  // An inward camera sees rays entering the cylinder (the smaller root), an outward one rays
  // leaving it (the larger).
  const double root = std::sqrt(discriminant);
  SurfaceCrossing crossing;
  crossing.t = p_.inward ? (-b - root) / (2 * a) : (-b + root) / (2 * a);
  const Vec3 x = o + crossing.t * direction;
  const double height = x.dot(p_.axis);
  double theta = std::atan2(x.dot(binormal_), x.dot(p_.reference));
  // The angle's representative nearest the middle of the grid (any for a full cylinder: the
  // caller wraps the column).
  const double mid = p_.theta0_rad + 0.5 * (std::max(p_.columns, 1) - 1) * p_.dtheta_rad;
  theta -= kTwoPi * std::floor((theta - mid + std::numbers::pi) / kTwoPi);
  crossing.u = (theta - p_.theta0_rad) / p_.dtheta_rad;
  crossing.v = (height - p_.h0) / p_.dh;
  crossing.normal = p_.inward ? -Radial(theta) : Radial(theta);
  return crossing;
}

double CylindricalSurface::ColumnBaseline() const {
  return 2 * p_.radius * std::sin(0.5 * std::abs(p_.dtheta_rad));
}

nlohmann::json CylindricalSurface::ToJson() const {
  return {{"surface", "cylinder"},
          {"axis_point", Vec3ToJson(p_.axis_point)},
          {"axis", Vec3ToJson(p_.axis)},
          {"reference", Vec3ToJson(p_.reference)},
          {"radius", p_.radius},
          {"theta0_rad", p_.theta0_rad},
          {"dtheta_rad", p_.dtheta_rad},
          {"h0", p_.h0},
          {"dh", p_.dh},
          {"facing", p_.inward ? "inward" : "outward"},
          {"down_sign", p_.down_sign},
          {"columns", p_.columns}};
}

CylindricalSurface CylindricalSurface::FromJson(const nlohmann::json& json) {
  const std::string what = "cylindrical camera field";
  Params p;
  p.axis_point = ReadVec3(json, "axis_point", what);
  p.axis = ReadVec3(json, "axis", what);
  p.reference = ReadVec3(json, "reference", what);
  p.radius = ReadNumber(json, "radius", what);
  p.theta0_rad = ReadNumber(json, "theta0_rad", what);
  p.dtheta_rad = ReadNumber(json, "dtheta_rad", what);
  p.h0 = ReadNumber(json, "h0", what);
  p.dh = ReadNumber(json, "dh", what);
  CheckInput(json.contains("facing") && json["facing"].is_string(),
             "{}: 'facing' must be inward or outward", what);
  const std::string facing = json["facing"].get<std::string>();
  CheckInput(facing == "inward" || facing == "outward", "{}: 'facing' must be inward or outward",
             what);
  p.inward = facing == "inward";
  p.down_sign = int(ReadNumber(json, "down_sign", what));
  p.columns = int(ReadNumber(json, "columns", what));
  return CylindricalSurface(p);
}

std::string CylindricalSurface::Describe() const {
  return fmt::format(
      "cylinder about ({:.4g}, {:.4g}, {:.4g}) + s·({:.3f}, {:.3f}, {:.3f}), radius {:.4g}, "
      "{:.3g}° per column{}, height step {:.4g}, cameras facing {}",
      p_.axis_point.x(), p_.axis_point.y(), p_.axis_point.z(), p_.axis.x(), p_.axis.y(),
      p_.axis.z(), p_.radius, std::abs(p_.dtheta_rad) * 180 / std::numbers::pi,
      periodic_ ? " (full turn)" : "", std::abs(p_.dh), p_.inward ? "inward" : "outward");
}

std::unique_ptr<SupportSurface> SupportSurfaceFromJson(const nlohmann::json& json) {
  CheckInput(json.is_object() && json.contains("surface") && json["surface"].is_string(),
             "camera field: 'surface' must be plane or cylinder");
  const std::string surface = json["surface"].get<std::string>();
  if (surface == "plane") return std::make_unique<PlanarSurface>(PlanarSurface::FromJson(json));
  if (surface == "cylinder")
    return std::make_unique<CylindricalSurface>(CylindricalSurface::FromJson(json));
  throw InputError(fmt::format("camera field: unknown surface '{}' (plane or cylinder)", surface));
}

// ---------------------------------------------------------------------------------------------
// Eq. 6-1: the camera field rayset over any support surface.

CameraFieldRayset::CameraFieldRayset(std::shared_ptr<const SupportSurface> surface, int columns,
                                     int rows, const Intrinsics& intrinsics)
    : surface_(std::move(surface)), columns_(columns), rows_(rows), intrinsics_(intrinsics) {
  CheckInput(surface_ != nullptr && columns > 0 && rows > 0,
             "camera field: grid {}x{} must be non-empty", columns, rows);
  intrinsics_.Check();
  CheckInput(!intrinsics_.has_distortion(),
             "camera field: the reference cameras must be free of lens distortion");
  const Lattice pixels = PerspectiveImage::PixelLattice(intrinsics.width, intrinsics.height);
  lattice_ = Lattice({LatticeAxis{"u", columns, 0, 1, surface_->periodic_columns()},
                      LatticeAxis{"v", rows, 0, 1, false}, pixels.axis(0), pixels.axis(1)});
}

PinholeCamera CameraFieldRayset::IdealCamera(double u, double v) const {
  Isometry3 world_from_cam = Isometry3::Identity();
  world_from_cam.linear() = surface_->CameraRotation(u, v);
  world_from_cam.translation() = surface_->Point(u, v);
  return PinholeCamera(intrinsics_, world_from_cam);
}

Ray CameraFieldRayset::Support(const Params& u) const {
  // Eq. 6-1: origin F(u, v), direction f · n + s′ ∂F̂/∂p + t′ ∂F̂/∂q.
  const Mat3 r = surface_->CameraRotation(u[0], u[1]);
  const Vec3 direction_cam((u[2] - intrinsics_.cx) / intrinsics_.fx,
                           (u[3] - intrinsics_.cy) / intrinsics_.fy, 1.0);
  return Ray(surface_->Point(u[0], u[1]), r * direction_cam);
}

std::optional<Params> CameraFieldRayset::Reverse(const Ray& ray) const {
  const std::optional<SurfaceCrossing> crossing = surface_->Intersect(ray.origin, ray.direction);
  if (!crossing) return std::nullopt;
  const Vec3 d = surface_->CameraRotation(crossing->u, crossing->v).transpose() * ray.direction;
  if (d.z() <= 1e-12) return std::nullopt;
  Params u(4);
  u << crossing->u, crossing->v, intrinsics_.cx + intrinsics_.fx * d.x() / d.z(),
      intrinsics_.cy + intrinsics_.fy * d.y() / d.z();
  return u;
}

Taxonomy CameraFieldRayset::ClassTaxonomy() {
  Taxonomy t;
  t.dimension = 4;
  t.continuous = true;
  t.classes = {"camera field"};
  t.families = {ReconstructionFamily::kPlenopticSampling, ReconstructionFamily::kDepthWarping};
  t.techniques = {"backward"};
  return t;
}

nlohmann::json CameraFieldRayset::ToJson() const {
  return {{"type", kType},
          {"surface", surface_->ToJson()},
          {"columns", columns_},
          {"rows", rows_},
          {"intrinsics",
           {{"w", intrinsics_.width},
            {"h", intrinsics_.height},
            {"fl_x", intrinsics_.fx},
            {"fl_y", intrinsics_.fy},
            {"cx", intrinsics_.cx},
            {"cy", intrinsics_.cy}}}};
}

CameraFieldRayset CameraFieldRayset::FromJson(const nlohmann::json& json) {
  const std::string what = kType;
  const nlohmann::json& k = ReadObject(json, "intrinsics", what);
  Intrinsics intrinsics;
  intrinsics.width = int(ReadNumber(k, "w", what));
  intrinsics.height = int(ReadNumber(k, "h", what));
  intrinsics.fx = ReadNumber(k, "fl_x", what);
  intrinsics.fy = ReadNumber(k, "fl_y", what);
  intrinsics.cx = ReadNumber(k, "cx", what);
  intrinsics.cy = ReadNumber(k, "cy", what);
  return CameraFieldRayset(SupportSurfaceFromJson(ReadObject(json, "surface", what)),
                           int(ReadNumber(json, "columns", what)),
                           int(ReadNumber(json, "rows", what)), intrinsics);
}

}  // namespace rayset::raysets
