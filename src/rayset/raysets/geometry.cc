#include "rayset/raysets/geometry.h"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {

std::optional<ParametricPlane::Hit> ParametricPlane::Intersect(const Vec3& point,
                                                               const Vec3& direction) const {
  const Vec3 n = a_axis.cross(b_axis);
  const double denominator = n.dot(direction);
  if (std::abs(denominator) <= 1e-12 * n.norm() * direction.norm()) return std::nullopt;
  Hit hit;
  hit.lambda = n.dot(origin - point) / denominator;
  // (a, b) from the normal equations of P − origin = a · a_axis + b · b_axis.
  const Vec3 offset = point + hit.lambda * direction - origin;
  const double aa = a_axis.dot(a_axis), ab = a_axis.dot(b_axis), bb = b_axis.dot(b_axis);
  const double ra = a_axis.dot(offset), rb = b_axis.dot(offset);
  const double det = aa * bb - ab * ab;
  hit.a = (ra * bb - rb * ab) / det;
  hit.b = (rb * aa - ra * ab) / det;
  return hit;
}

void ParametricPlane::Check(const std::string& what) const {
  CheckInput(origin.allFinite() && a_axis.allFinite() && b_axis.allFinite(),
             "{}: plane origin and axes must be finite", what);
  const double area = a_axis.cross(b_axis).norm();
  CheckInput(area > 1e-12 * a_axis.norm() * b_axis.norm() && area > 0,
             "{}: plane axes ({}, {}, {}) and ({}, {}, {}) must be independent", what, a_axis.x(),
             a_axis.y(), a_axis.z(), b_axis.x(), b_axis.y(), b_axis.z());
}

nlohmann::json ParametricPlane::ToJson() const {
  return {{"origin", Vec3ToJson(origin)},
          {"a_axis", Vec3ToJson(a_axis)},
          {"b_axis", Vec3ToJson(b_axis)}};
}

ParametricPlane ParametricPlane::FromJson(const nlohmann::json& json, const std::string& what) {
  ParametricPlane plane;
  plane.origin = ReadVec3(json, "origin", what);
  plane.a_axis = ReadVec3(json, "a_axis", what);
  plane.b_axis = ReadVec3(json, "b_axis", what);
  plane.Check(what);
  return plane;
}

void CheckAngleAxis(const LatticeAxis& axis, const std::string& what) {
  if (!axis.periodic) return;
  const double span = std::abs(axis.count * axis.step);
  CheckInput(std::abs(span - 2 * std::numbers::pi) < 1e-9,
             "{}: periodic axis '{}' must span 2π (count · step), not {}", what, axis.name, span);
}

double WrapAngleToAxis(double angle_rad, const LatticeAxis& axis) {
  const double two_pi = 2 * std::numbers::pi;
  const double low = axis.first + 0.5 * (axis.count - 1) * axis.step - std::numbers::pi;
  const double turns = std::floor((angle_rad - low) / two_pi);
  return angle_rad - turns * two_pi;
}

}  // namespace rayset::raysets
