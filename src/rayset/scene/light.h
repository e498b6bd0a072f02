#pragma once

#include <limits>

#include "rayset/core/ray.h"

namespace rayset::scene {

// What a light delivers to a surface point: the unit direction towards the light, the distance
// to it (+inf for a directional light) and the irradiance on a surface facing it (linear RGB).
struct IncidentLight {
  Vec3 to_light = Vec3::UnitZ();
  double distance = std::numeric_limits<double>::infinity();
  Vec3 irradiance = Vec3::Zero();
};

// A point light (radiant intensity I, irradiance I / r² at distance r) or a directional light
// (irradiance E on a surface facing it, from everywhere along `direction`).
struct Light {
  enum class Kind { kPoint, kDirectional };
  Kind kind = Kind::kDirectional;
  // Directional only: the direction the light travels in (unit after Check()).
  Vec3 direction = -Vec3::UnitZ();
  // Point only: the light's position in the world.
  Vec3 position = Vec3::Zero();
  // I for a point light, E for a directional one; linear RGB, non-negative.
  Vec3 rgb = Vec3::Ones();

  static Light Point(const Vec3& position, const Vec3& intensity);
  static Light Directional(const Vec3& direction, const Vec3& irradiance);

  // Throws InputError for a zero or non-finite direction, a non-finite position or a negative
  // or non-finite colour.
  void Check() const;
  IncidentLight Incident(const Vec3& point) const;
};

}  // namespace rayset::scene
