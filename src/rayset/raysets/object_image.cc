#include "rayset/raysets/object_image.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {

ObjectImage::ObjectImage(const ParametricPlane& camera_plane, const Vec3& object_center,
                         Lattice lattice)
    : plane_(camera_plane), object_center_(object_center), lattice_(std::move(lattice)) {
  plane_.Check("object image camera plane");
  CheckInput(object_center.allFinite(), "object image: object centre must be finite");
  const double height = plane_.normal().dot(object_center - plane_.origin);
  CheckInput(std::abs(height) > 1e-12 * (1 + (object_center - plane_.origin).norm()),
             "object image: object centre ({}, {}, {}) lies on the camera plane", object_center.x(),
             object_center.y(), object_center.z());
  CheckInput(lattice_.dimension() == 2, "object image: lattice must be 2D (u, v), not {}D",
             lattice_.dimension());
}

ObjectImage ObjectImage::FromJson(const nlohmann::json& json) {
  return ObjectImage(ParametricPlane::FromJson(ReadObject(json, "camera_plane", kType), kType),
                     ReadVec3(json, "object_center", kType), ReadLattice(json, 2, kType));
}

Taxonomy ObjectImage::ClassTaxonomy() {
  return {2,
          true,
          {"planar image", "multiple centres of projection", "object image"},
          {ReconstructionFamily::kDepthWarping},
          {"backward", "forward"}};
}

Ray ObjectImage::Support(const Params& u) const {
  // Eq. 3-7: S = (F(u, v), Θ(O − F(u, v)), Φ(O − F(u, v))).
  const Vec3 start = plane_.At(u[0], u[1]);
  return Ray(start, object_center_ - start);
}

std::optional<Params> ObjectImage::Reverse(const Ray& ray) const {
  const std::optional<ParametricPlane::Hit> hit = plane_.Intersect(ray.origin, ray.direction);
  if (!hit) return std::nullopt;
  const Vec3 to_center = object_center_ - plane_.At(hit->a, hit->b);
  if (to_center.normalized().dot(ray.direction) < std::cos(kReverseAngleTolerance_rad))
    return std::nullopt;
  Params u(2);
  u << hit->a, hit->b;
  return u;
}

nlohmann::json ObjectImage::ToJson() const {
  return {{"type", kType},
          {"camera_plane", plane_.ToJson()},
          {"object_center", Vec3ToJson(object_center_)},
          {"lattice", LatticeToJson(lattice_)}};
}

}  // namespace rayset::raysets
