#include "rayset/scene/light.h"

#include <cmath>

#include "rayset/core/error.h"

namespace rayset::scene {

Light Light::Point(const Vec3& position, const Vec3& intensity) {
  Light light;
  light.kind = Kind::kPoint;
  light.position = position;
  light.rgb = intensity;
  light.Check();
  return light;
}

Light Light::Directional(const Vec3& direction, const Vec3& irradiance) {
  Light light;
  light.kind = Kind::kDirectional;
  light.direction = direction;
  light.rgb = irradiance;
  light.Check();
  light.direction.normalize();
  return light;
}

void Light::Check() const {
  CheckInput(rgb.allFinite() && rgb.minCoeff() >= 0, "light colour ({}, {}, {}) must be >= 0",
             rgb.x(), rgb.y(), rgb.z());
  if (kind == Kind::kDirectional) {
    CheckInput(direction.allFinite() && direction.norm() > 0,
               "directional light needs a non-zero direction");
  } else {
    CheckInput(position.allFinite(), "point light position must be finite");
  }
}

IncidentLight Light::Incident(const Vec3& point) const {
  IncidentLight incident;
  if (kind == Kind::kDirectional) {
    incident.to_light = -direction.normalized();
    incident.irradiance = rgb;
    return incident;
  }
  const Vec3 offset = position - point;
  const double distance2 = offset.squaredNorm();
  incident.distance = std::sqrt(distance2);
  incident.to_light = offset / incident.distance;
  incident.irradiance = rgb / distance2;
  return incident;
}

}  // namespace rayset::scene
