#pragma once

#include <memory>

#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

#include "rayset/core/ray.h"

namespace rayset::raysets {

// The path of a strip camera (Eq. 3-9, Fig. 3-9): where the camera is, C(u), where it looks,
// d(u), and the direction of its one-pixel-wide strip, k(u), as functions of the path
// parameter u. Implementations are immutable.
class StripPath {
 public:
  virtual ~StripPath() = default;

  virtual Vec3 Center(double u) const = 0;
  // dC/du, for the reverse mapping's search along the path.
  virtual Vec3 CenterDerivative(double u) const = 0;
  virtual Vec3 Direction(double u) const = 0;
  virtual Vec3 StripDirection(double u) const = 0;
  // {"kind": …, …}; StripPathFromJson rebuilds it.
  virtual nlohmann::json ToJson() const = 0;
};

// A straight path at constant velocity with a fixed orientation (a push-broom camera):
// C(u) = origin + u · velocity, d(u) = d, k(u) = k.
class LinearStripPath final : public StripPath {
 public:
  // Throws InputError when a vector is not finite, the velocity or d is zero, or d ∥ k.
  LinearStripPath(const Vec3& origin, const Vec3& velocity, const Vec3& d, const Vec3& k);

  Vec3 Center(double u) const override { return origin_ + u * velocity_; }
  Vec3 CenterDerivative(double) const override { return velocity_; }
  Vec3 Direction(double) const override { return d_; }
  Vec3 StripDirection(double) const override { return k_; }
  nlohmann::json ToJson() const override;

 private:
  Vec3 origin_, velocity_, d_, k_;
};

// A circle of radius R about the vertical axis through `center` (z is up), u the angle of the
// camera about it: C(u) = center + R (cos u, sin u, 0). d and k turn with the camera: they are
// given in its moving frame (e_radial(u), e_tangent(u), e_z), e_radial = (cos u, sin u, 0),
// e_tangent = (−sin u, cos u, 0); d = (1, 0, 0), k = (0, 0, 1) looks outwards with vertical
// strips.
class CircularStripPath final : public StripPath {
 public:
  // Throws InputError when a value is not finite, R is not positive, d is zero or d ∥ k.
  CircularStripPath(const Vec3& center, double radius, const Vec3& d_local, const Vec3& k_local);

  Vec3 Center(double u) const override;
  Vec3 CenterDerivative(double u) const override;
  Vec3 Direction(double u) const override { return ToWorld(u, d_local_); }
  Vec3 StripDirection(double u) const override { return ToWorld(u, k_local_); }
  nlohmann::json ToJson() const override;

 private:
  Vec3 ToWorld(double u, const Vec3& local) const;

  Vec3 center_;
  double radius_ = 1;
  Vec3 d_local_, k_local_;
};

// Rebuilds a path from its ToJson(); throws InputError for an unknown kind or bad fields.
std::shared_ptr<const StripPath> StripPathFromJson(const nlohmann::json& json);

}  // namespace rayset::raysets
