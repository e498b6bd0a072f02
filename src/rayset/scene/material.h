#pragma once

#include "rayset/core/ray.h"
#include "rayset/scene/texture.h"

namespace rayset::scene {

// A surface's reflectance: a Lambertian diffuse part whose albedo ρ comes from a texture, plus a
// normalised Blinn-Phong highlight, the view-dependent part:
//   f(ω_i, ω_o) = ρ / π + k_s (s + 8) / (8π) (n · h)^s,   h = (ω_i + ω_o) / |ω_i + ω_o|.
// The (s + 8) / (8π) factor keeps the highlight's reflected energy roughly independent of s.
struct Material {
  // Diffuse albedo ρ, linear RGB in [0, 1].
  Texture diffuse = Texture::Constant(Vec3::Constant(0.5));
  // Specular colour k_s, linear RGB in [0, 1]; zero for a purely diffuse surface.
  Vec3 specular = Vec3::Zero();
  // Blinn-Phong exponent s; larger is a smaller, sharper highlight.
  double shininess = 64;

  // Throws InputError when k_s is outside [0, 1] or s is negative or not finite.
  void Check() const;
};

// The BRDF above for unit vectors: `normal` the shading normal, `to_light` ω_i and `to_viewer`
// ω_o, both pointing away from the surface; `albedo` is ρ at the point. Zero below the surface.
Vec3 BlinnPhongBrdf(const Material& material, const Vec3& albedo, const Vec3& normal,
                    const Vec3& to_light, const Vec3& to_viewer);

}  // namespace rayset::scene
