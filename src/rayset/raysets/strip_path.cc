#include "rayset/raysets/strip_path.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {
namespace {

constexpr const char* kLinear = "linear";
constexpr const char* kCircular = "circular";

void CheckOrientation(const Vec3& d, const Vec3& k, const std::string& what) {
  CheckInput(d.allFinite() && k.allFinite(), "{}: d and k must be finite", what);
  CheckInput(d.norm() > 0, "{}: viewing direction d must not be zero", what);
  CheckInput(d.cross(k).norm() > 1e-12 * d.norm() * k.norm() && k.norm() > 0,
             "{}: strip direction k must not be zero or parallel to d", what);
}

}  // namespace

LinearStripPath::LinearStripPath(const Vec3& origin, const Vec3& velocity, const Vec3& d,
                                 const Vec3& k)
    : origin_(origin), velocity_(velocity), d_(d), k_(k) {
  CheckInput(origin.allFinite() && velocity.allFinite(),
             "linear strip path: origin and velocity must be finite");
  CheckInput(velocity.norm() > 0, "linear strip path: velocity must not be zero");
  CheckOrientation(d, k, "linear strip path");
}

nlohmann::json LinearStripPath::ToJson() const {
  return {{"kind", kLinear},
          {"origin", Vec3ToJson(origin_)},
          {"velocity", Vec3ToJson(velocity_)},
          {"d", Vec3ToJson(d_)},
          {"k", Vec3ToJson(k_)}};
}

CircularStripPath::CircularStripPath(const Vec3& center, double radius, const Vec3& d_local,
                                     const Vec3& k_local)
    : center_(center), radius_(radius), d_local_(d_local), k_local_(k_local) {
  CheckInput(center.allFinite(), "circular strip path: centre must be finite");
  CheckInput(std::isfinite(radius) && radius > 0, "circular strip path: radius {} must be positive",
             radius);
  CheckOrientation(d_local, k_local, "circular strip path");
}

Vec3 CircularStripPath::Center(double u) const {
  return center_ + radius_ * Vec3(std::cos(u), std::sin(u), 0);
}

Vec3 CircularStripPath::CenterDerivative(double u) const {
  return radius_ * Vec3(-std::sin(u), std::cos(u), 0);
}

Vec3 CircularStripPath::ToWorld(double u, const Vec3& local) const {
  const double c = std::cos(u), s = std::sin(u);
  return {local.x() * c - local.y() * s, local.x() * s + local.y() * c, local.z()};
}

nlohmann::json CircularStripPath::ToJson() const {
  return {{"kind", kCircular},
          {"center", Vec3ToJson(center_)},
          {"radius", radius_},
          {"d_local", Vec3ToJson(d_local_)},
          {"k_local", Vec3ToJson(k_local_)}};
}

std::shared_ptr<const StripPath> StripPathFromJson(const nlohmann::json& json) {
  const std::string what = "strip path";
  CheckInput(json.is_object() && json.contains("kind") && json.at("kind").is_string(),
             "{}: needs a string 'kind' ('{}' or '{}')", what, kLinear, kCircular);
  const std::string kind = json.at("kind").get<std::string>();
  if (kind == kLinear)
    return std::make_shared<LinearStripPath>(ReadVec3(json, "origin", what),
                                             ReadVec3(json, "velocity", what),
                                             ReadVec3(json, "d", what), ReadVec3(json, "k", what));
  if (kind == kCircular)
    return std::make_shared<CircularStripPath>(
        ReadVec3(json, "center", what), ReadNumber(json, "radius", what),
        ReadVec3(json, "d_local", what), ReadVec3(json, "k_local", what));
  throw InputError(
      fmt::format("{}: unknown kind '{}' (expected '{}' or '{}')", what, kind, kLinear, kCircular));
}

}  // namespace rayset::raysets
