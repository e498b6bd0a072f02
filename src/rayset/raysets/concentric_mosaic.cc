#include "rayset/raysets/concentric_mosaic.h"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/geometry.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {

namespace {

const char* ToString(RadialSpacing spacing) {
  return spacing == RadialSpacing::kSquareRoot ? "sqrt" : "uniform";
}

}  // namespace

ConcentricMosaic::ConcentricMosaic(const Vec3& center, double focal, Lattice lattice,
                                   RadialSpacing spacing)
    : center_(center), focal_(focal), lattice_(std::move(lattice)), spacing_(spacing) {
  CheckInput(center.allFinite(), "concentric mosaic: centre must be finite");
  CheckInput(std::isfinite(focal) && focal > 0,
             "concentric mosaic: focal length {} must be positive", focal);
  CheckInput(lattice_.dimension() == 3, "concentric mosaic: lattice must be 3D (r, α, v), not {}D",
             lattice_.dimension());
  CheckAngleAxis(lattice_.axis(1), "concentric mosaic");
}

ConcentricMosaic ConcentricMosaic::FromJson(const nlohmann::json& json) {
  // Files written before the spacing was stored have uniform radii.
  RadialSpacing spacing = RadialSpacing::kUniform;
  if (json.contains("radial_spacing")) {
    const nlohmann::json& name = json["radial_spacing"];
    CheckInput(
        name == ToString(RadialSpacing::kUniform) || name == ToString(RadialSpacing::kSquareRoot),
        "{}: radial_spacing {} must be \"uniform\" or \"sqrt\"", kType, name.dump());
    if (name == ToString(RadialSpacing::kSquareRoot)) spacing = RadialSpacing::kSquareRoot;
  }
  return ConcentricMosaic(ReadVec3(json, "center", kType), ReadNumber(json, "focal", kType),
                          ReadLattice(json, 3, kType), spacing);
}

double ConcentricMosaic::RadiusOf(double radial) const {
  if (spacing_ == RadialSpacing::kUniform) return radial;
  return std::copysign(std::sqrt(std::abs(radial)), radial);
}

double ConcentricMosaic::RadialOf(double radius) const {
  return spacing_ == RadialSpacing::kUniform ? radius : radius * std::abs(radius);
}

Taxonomy ConcentricMosaic::ClassTaxonomy() {
  return {3,
          true,
          {"3D continuous rayset", "concentric mosaics"},
          {ReconstructionFamily::kPlenopticSampling},
          {"backward"}};
}

Ray ConcentricMosaic::Support(const Params& u) const {
  // Eq. 3-11: S = (O + r (cos α, sin α, 0), α + π/2, atan2(v, f)).
  const double r = RadiusOf(u[0]), alpha = u[1];
  const Vec3 start = center_ + r * Vec3(std::cos(alpha), std::sin(alpha), 0);
  return Ray(start, DirectionFromAngles(alpha + std::numbers::pi / 2, std::atan2(u[2], focal_)));
}

std::optional<Params> ConcentricMosaic::Reverse(const Ray& ray) const {
  const Vec3& v = ray.direction;
  const double horizontal = std::hypot(v.x(), v.y());
  if (horizontal <= 1e-12) return std::nullopt;
  // α from θ = α + π/2; r is the signed distance of the ray's vertical plane from O, measured
  // along (cos α, sin α), the same wherever along the line the ray starts.
  const double alpha = WrapAngleToAxis(Theta(v) - std::numbers::pi / 2, lattice_.axis(1));
  const Vec3 offset = ray.origin - center_;
  Params u(3);
  u << RadialOf(offset.x() * std::cos(alpha) + offset.y() * std::sin(alpha)), alpha,
      focal_ * v.z() / horizontal;
  return u;
}

nlohmann::json ConcentricMosaic::ToJson() const {
  return {{"type", kType},
          {"center", Vec3ToJson(center_)},
          {"focal", focal_},
          {"lattice", LatticeToJson(lattice_)},
          {"radial_spacing", ToString(spacing_)}};
}

}  // namespace rayset::raysets
