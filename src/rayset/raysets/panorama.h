#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/rayset.h"

namespace rayset::raysets {

// A cylindrical panorama (Eq. 3-8): every ray starts at the centre of projection C; u is the
// ray's azimuth θ about the world z axis (z is up, as in the thesis) and v the height of the
// pixel on the cylinder of radius f (the focal length), so φ = atan2(v, f).
//
// The u axis is an angle: when periodic it must span 2π (a full panorama); Reverse returns u in
// the turn centred on the axis's samples. The v axis may have a negative step (image rows run
// downwards).
//
// Reverse mapping: single centre of projection, so a ray is identified by its direction alone
// (QuickTime VR's sub-space: the viewer stays at C).
class CylindricalPanorama final : public Rayset {
 public:
  static constexpr const char* kType = "cylindrical_panorama";

  // Throws InputError when f is not positive, C not finite, the lattice not 2D or a periodic
  // u axis does not span 2π.
  CylindricalPanorama(const Vec3& center, double focal, Lattice lattice);
  static CylindricalPanorama FromJson(const nlohmann::json& json);
  // Figs. 3-1, 3-2: 2D continuous, a non-planar image with a single centre of projection.
  static Taxonomy ClassTaxonomy();

  const Vec3& center() const { return center_; }
  double focal() const { return focal_; }

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  // nullopt for a vertical direction (no azimuth, no height on the cylinder).
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  Vec3 center_;
  double focal_ = 1;
  Lattice lattice_;
};

}  // namespace rayset::raysets
