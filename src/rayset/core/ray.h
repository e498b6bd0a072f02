#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace rayset {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Eq. 3-5: the angles of a direction; θ in (−π, π] about the z axis, φ in [−π/2, π/2] above
// the x-y plane.
inline double Theta(const Vec3& v) { return std::atan2(v.y(), v.x()); }
inline double Phi(const Vec3& v) { return std::asin(std::clamp(v.z() / v.norm(), -1.0, 1.0)); }

// The unit direction with the given angles; the inverse of (Theta, Phi).
inline Vec3 DirectionFromAngles(double theta_rad, double phi_rad) {
  return {std::cos(phi_rad) * std::cos(theta_rad), std::cos(phi_rad) * std::sin(theta_rad),
          std::sin(phi_rad)};
}

// A ray of the 5D ray space (x, y, z, θ, φ): an origin and a unit direction.
struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();

  Ray() = default;
  Ray(const Vec3& origin, const Vec3& direction)
      : origin(origin), direction(direction.normalized()) {}

  double theta() const { return Theta(direction); }
  double phi() const { return Phi(direction); }
  Vec3 At(double t) const { return origin + t * direction; }
};

}  // namespace rayset
