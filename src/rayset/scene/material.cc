#include "rayset/scene/material.h"

#include <cmath>
#include <numbers>

#include "rayset/core/error.h"

namespace rayset::scene {

void Material::Check() const {
  CheckInput(specular.allFinite() && specular.minCoeff() >= 0 && specular.maxCoeff() <= 1,
             "specular colour ({}, {}, {}) must lie in [0, 1]", specular.x(), specular.y(),
             specular.z());
  CheckInput(std::isfinite(shininess) && shininess >= 0, "shininess {} must be non-negative",
             shininess);
}

Vec3 BlinnPhongBrdf(const Material& material, const Vec3& albedo, const Vec3& normal,
                    const Vec3& to_light, const Vec3& to_viewer) {
  if (normal.dot(to_light) <= 0 || normal.dot(to_viewer) <= 0) return Vec3::Zero();
  Vec3 brdf = albedo / std::numbers::pi;
  if (material.specular.maxCoeff() > 0) {
    const Vec3 half = (to_light + to_viewer).normalized();
    const double n_dot_h = std::max(0.0, normal.dot(half));
    const double lobe =
        (material.shininess + 8) / (8 * std::numbers::pi) * std::pow(n_dot_h, material.shininess);
    brdf += lobe * material.specular;
  }
  return brdf;
}

}  // namespace rayset::scene
