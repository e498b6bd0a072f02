#include "rayset/raysets/parallel.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {

ParallelImage::ParallelImage(const ParametricPlane& camera_plane, double theta0_rad,
                             double phi0_rad, Lattice lattice)
    : plane_(camera_plane),
      theta0_rad_(theta0_rad),
      phi0_rad_(phi0_rad),
      direction_(DirectionFromAngles(theta0_rad, phi0_rad)),
      lattice_(std::move(lattice)) {
  plane_.Check("parallel image camera plane");
  CheckInput(std::isfinite(theta0_rad) && std::isfinite(phi0_rad),
             "parallel image: viewing direction ({}, {}) must be finite", theta0_rad, phi0_rad);
  CheckInput(std::abs(plane_.normal().dot(direction_)) > 1e-9,
             "parallel image: viewing direction (θ0={}, φ0={}) lies in the camera plane",
             theta0_rad, phi0_rad);
  CheckInput(lattice_.dimension() == 2, "parallel image: lattice must be 2D (u, v), not {}D",
             lattice_.dimension());
}

ParallelImage ParallelImage::FromJson(const nlohmann::json& json) {
  return ParallelImage(ParametricPlane::FromJson(ReadObject(json, "camera_plane", kType), kType),
                       ReadNumber(json, "theta0_rad", kType), ReadNumber(json, "phi0_rad", kType),
                       ReadLattice(json, 2, kType));
}

Taxonomy ParallelImage::ClassTaxonomy() {
  return {2,
          true,
          {"planar image", "multiple centres of projection", "parallel image"},
          {ReconstructionFamily::kDepthWarping, ReconstructionFamily::kTextureMapping},
          {"backward", "forward"}};
}

Ray ParallelImage::Support(const Params& u) const {
  // Eq. 3-6: S = (F(u, v), θ0, φ0).
  return Ray(plane_.At(u[0], u[1]), direction_);
}

std::optional<Params> ParallelImage::Reverse(const Ray& ray) const {
  if (ray.direction.dot(direction_) < std::cos(kReverseAngleTolerance_rad)) return std::nullopt;
  const std::optional<ParametricPlane::Hit> hit = plane_.Intersect(ray.origin, ray.direction);
  if (!hit) return std::nullopt;
  Params u(2);
  u << hit->a, hit->b;
  return u;
}

nlohmann::json ParallelImage::ToJson() const {
  return {{"type", kType},
          {"camera_plane", plane_.ToJson()},
          {"theta0_rad", theta0_rad_},
          {"phi0_rad", phi0_rad_},
          {"lattice", LatticeToJson(lattice_)}};
}

}  // namespace rayset::raysets
