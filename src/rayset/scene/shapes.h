#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "rayset/core/ray.h"
#include "rayset/scene/texture.h"

namespace rayset::scene {

// The analytic primitives of a scene, in world coordinates (metres). Their intersections are
// computed in double precision, so depth matches the closed forms; the BVH only finds candidates.

struct Sphere {
  Vec3 center = Vec3::Zero();
  double radius_m = 1;
  // Throws InputError for a non-finite centre or a radius that is not positive.
  void Check() const;
};

// A finite rectangle (two-sided): the points corner + s · edge_u + t · edge_v, s, t ∈ [0, 1].
// The edges must be perpendicular; its normal is edge_u × edge_v, normalised.
struct Rectangle {
  Vec3 corner = Vec3::Zero();
  Vec3 edge_u = Vec3::UnitX();
  Vec3 edge_v = Vec3::UnitY();
  // Throws InputError for zero, non-finite or non-perpendicular edges.
  void Check() const;
  Vec3 normal() const { return edge_u.cross(edge_v).normalized(); }
};

// An oriented box: `center`, half its side lengths along its own axes, and the rotation that
// takes box axes to world axes.
struct Box {
  Vec3 center = Vec3::Zero();
  Vec3 half_size_m = Vec3::Constant(0.5);
  Mat3 world_from_box = Mat3::Identity();
  // Throws InputError for non-positive sizes or a rotation that is not orthonormal.
  void Check() const;
  // Face f ∈ [0, 6): axis f / 2, on the positive side for even f; as an outward-facing rectangle.
  Rectangle Face(int f) const;
};

// Where a ray meets a primitive: distance along the (unit) ray direction, unit geometric normal
// on the side the ray came from, and the texture lookup point.
struct PrimitiveHit {
  double distance = 0;
  Vec3 normal = Vec3::UnitZ();
  TexturePoint texture;
};

// Nearest intersection with t ∈ (t_min, t_max); `ray.direction` must be unit.
std::optional<PrimitiveHit> IntersectSphere(const Sphere& sphere, const Ray& ray, double t_min,
                                            double t_max);
// As above, for the rectangle's plane; the hit is not tested against the rectangle's edges (the
// caller knows the triangle hit lies on it). Texture position is (s·|edge_u|, t·|edge_v|, 0).
std::optional<PrimitiveHit> IntersectRectanglePlane(const Rectangle& rectangle, const Ray& ray);

}  // namespace rayset::scene
