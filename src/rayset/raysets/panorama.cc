#include "rayset/raysets/panorama.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/geometry.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {

CylindricalPanorama::CylindricalPanorama(const Vec3& center, double focal, Lattice lattice)
    : center_(center), focal_(focal), lattice_(std::move(lattice)) {
  CheckInput(center.allFinite(), "cylindrical panorama: centre must be finite");
  CheckInput(std::isfinite(focal) && focal > 0,
             "cylindrical panorama: focal length {} must be positive", focal);
  CheckInput(lattice_.dimension() == 2, "cylindrical panorama: lattice must be 2D (u, v), not {}D",
             lattice_.dimension());
  CheckAngleAxis(lattice_.axis(0), "cylindrical panorama");
}

CylindricalPanorama CylindricalPanorama::FromJson(const nlohmann::json& json) {
  return CylindricalPanorama(ReadVec3(json, "center", kType), ReadNumber(json, "focal", kType),
                             ReadLattice(json, 2, kType));
}

Taxonomy CylindricalPanorama::ClassTaxonomy() {
  return {2,
          true,
          {"non-planar image", "cylindrical panorama", "single centre of projection"},
          {ReconstructionFamily::kPlenopticSampling, ReconstructionFamily::kDepthWarping},
          {"backward", "forward"}};
}

Ray CylindricalPanorama::Support(const Params& u) const {
  // Eq. 3-8: S = (C, u, atan2(v, f)).
  return Ray(center_, DirectionFromAngles(u[0], std::atan2(u[1], focal_)));
}

std::optional<Params> CylindricalPanorama::Reverse(const Ray& ray) const {
  const Vec3& v = ray.direction;
  const double horizontal = std::hypot(v.x(), v.y());
  if (horizontal <= 1e-12) return std::nullopt;
  Params u(2);
  // Inverse of Eq. 3-8: u = θ, v = f tan φ.
  u << WrapAngleToAxis(Theta(v), lattice_.axis(0)), focal_ * v.z() / horizontal;
  return u;
}

nlohmann::json CylindricalPanorama::ToJson() const {
  return {{"type", kType},
          {"center", Vec3ToJson(center_)},
          {"focal", focal_},
          {"lattice", LatticeToJson(lattice_)}};
}

}  // namespace rayset::raysets
