#include "rayset/scene/shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <Eigen/LU>

#include "rayset/core/error.h"

namespace rayset::scene {

void Sphere::Check() const {
  CheckInput(center.allFinite(), "sphere centre must be finite");
  CheckInput(std::isfinite(radius_m) && radius_m > 0, "sphere radius {} must be positive",
             radius_m);
}

void Rectangle::Check() const {
  CheckInput(corner.allFinite() && edge_u.allFinite() && edge_v.allFinite(),
             "rectangle corner and edges must be finite");
  CheckInput(edge_u.norm() > 0 && edge_v.norm() > 0, "rectangle edges must be non-zero");
  CheckInput(std::abs(edge_u.normalized().dot(edge_v.normalized())) < 1e-6,
             "rectangle edges must be perpendicular (cos angle {:.3g})",
             edge_u.normalized().dot(edge_v.normalized()));
}

void Box::Check() const {
  CheckInput(center.allFinite(), "box centre must be finite");
  CheckInput(half_size_m.allFinite() && half_size_m.minCoeff() > 0,
             "box size ({}, {}, {}) must be positive", 2 * half_size_m.x(), 2 * half_size_m.y(),
             2 * half_size_m.z());
  CheckInput((world_from_box.transpose() * world_from_box - Mat3::Identity()).norm() < 1e-6 &&
                 world_from_box.determinant() > 0,
             "box rotation is not a rotation");
}

Rectangle Box::Face(int f) const {
  const int axis = f / 2;
  const double sign = f % 2 == 0 ? 1.0 : -1.0;
  // The two in-face axes, ordered so that edge_u × edge_v points outward.
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  const Vec3 normal = sign * world_from_box.col(axis);
  Vec3 edge_u = 2 * half_size_m[a] * world_from_box.col(a);
  const Vec3 edge_v = 2 * half_size_m[b] * world_from_box.col(b);
  if (sign < 0) edge_u = -edge_u;
  Rectangle face;
  face.edge_u = edge_u;
  face.edge_v = edge_v;
  face.corner = center + half_size_m[axis] * normal - 0.5 * edge_u - 0.5 * edge_v;
  return face;
}

std::optional<PrimitiveHit> IntersectSphere(const Sphere& sphere, const Ray& ray, double t_min,
                                            double t_max) {
  // |o + t d − c|² = R² with |d| = 1: t = −b ± √(b² − c), b = d · (o − c), c = |o − c|² − R².
  // The root of larger magnitude first, the other from Vieta's t0 · t1 = c, to avoid
  // cancellation.
  const Vec3 offset = ray.origin - sphere.center;
  const double b = ray.direction.dot(offset);
  const double c = offset.squaredNorm() - sphere.radius_m * sphere.radius_m;
  const double discriminant = b * b - c;
  if (discriminant < 0) return std::nullopt;
  const double q = -(b + std::copysign(std::sqrt(discriminant), b));
  double t0 = q, t1 = q != 0 ? c / q : 0;
  if (t0 > t1) std::swap(t0, t1);
  const double t = t0 > t_min ? t0 : t1;
  if (!(t > t_min && t < t_max)) return std::nullopt;
  PrimitiveHit hit;
  hit.distance = t;
  const Vec3 local = ray.At(t) - sphere.center;
  const Vec3 outward = local / sphere.radius_m;
  hit.normal = outward.dot(ray.direction) > 0 ? -outward : outward;
  hit.texture.position = local;
  // Equirectangular uv: longitude about +z, latitude from the equator.
  hit.texture.uv = {0.5 + std::atan2(outward.y(), outward.x()) / (2 * std::numbers::pi),
                    0.5 + std::asin(std::clamp(outward.z(), -1.0, 1.0)) / std::numbers::pi};
  return hit;
}

std::optional<PrimitiveHit> IntersectRectanglePlane(const Rectangle& rectangle, const Ray& ray) {
  const Vec3 normal = rectangle.normal();
  const double denominator = ray.direction.dot(normal);
  if (denominator == 0) return std::nullopt;
  PrimitiveHit hit;
  hit.distance = (rectangle.corner - ray.origin).dot(normal) / denominator;
  hit.normal = denominator > 0 ? -normal : normal;
  const Vec3 local = ray.At(hit.distance) - rectangle.corner;
  const double length_u = rectangle.edge_u.norm(), length_v = rectangle.edge_v.norm();
  const double s_m = local.dot(rectangle.edge_u) / length_u;
  const double t_m = local.dot(rectangle.edge_v) / length_v;
  hit.texture.position = {s_m, t_m, 0};
  hit.texture.uv = {s_m / length_u, t_m / length_v};
  return hit;
}

}  // namespace rayset::scene
