#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/rayset.h"

namespace rayset::raysets {

// Concentric mosaics (Eq. 3-11, Fig. 3-11), a 3D rayset: the ray (r, α, v) starts at
// C = O + r (cos α, sin α, 0) on the circle of radius r in the horizontal plane through O
// (z is up), points along the circle's counter-clockwise tangent (θ = α + π/2), and rises by
// φ = atan2(v, f). With r = 0 it is a cylindrical panorama (with u = α + π/2); with α fixed it is
// a semi-parallel image: its strips (fixed r) are parallel to each other, perspective within.
//
// The radial axis holds r itself (uniform spacing) or, as in Shum and He's original (thesis
// 4.1.2: radii at R √(k/n), rings of equal area), the signed squared radius w = r |r|, so that
// the regular lattice's evenly spaced w are square-root spaced radii.
//
// The α axis is an angle: when periodic it must span 2π; Reverse returns α in the turn centred
// on the axis's samples. A negative r is the clockwise tangent ray of the circle of radius |r|.
//
// Reverse mapping: a ray is identified with the mosaic ray in the same vertical plane and with
// the same elevation angle (concentric mosaics' rendering without depth correction: vertical
// parallax is ignored). It is exact for the rayset's own rays.
enum class RadialSpacing {
  kUniform,    // the radial parameter is the signed radius r (m)
  kSquareRoot  // the radial parameter is the signed squared radius w = r |r| (m²)
};

class ConcentricMosaic final : public Rayset {
 public:
  static constexpr const char* kType = "concentric_mosaic";

  // Throws InputError when f is not positive, O not finite, the lattice not 3D or a periodic
  // α axis does not span 2π.
  ConcentricMosaic(const Vec3& center, double focal, Lattice lattice,
                   RadialSpacing spacing = RadialSpacing::kUniform);
  static ConcentricMosaic FromJson(const nlohmann::json& json);
  // Fig. 3-1: 3D continuous.
  static Taxonomy ClassTaxonomy();

  const Vec3& center() const { return center_; }
  double focal() const { return focal_; }
  RadialSpacing radial_spacing() const { return spacing_; }
  // The signed radius of a radial parameter, and back.
  double RadiusOf(double radial) const;
  double RadialOf(double radius) const;

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  // nullopt for a vertical direction.
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  Vec3 center_;
  double focal_ = 1;
  Lattice lattice_;
  RadialSpacing spacing_ = RadialSpacing::kUniform;
};

}  // namespace rayset::raysets
