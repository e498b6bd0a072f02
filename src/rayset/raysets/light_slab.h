#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/rayset.h"
#include "rayset/raysets/geometry.h"

namespace rayset::raysets {

// A light slab (Eq. 3-10, Fig. 3-10), the two-plane parameterisation of light field and
// lumigraph rendering, a 4D rayset: the ray (u, v, s, t) starts at F(u, v) on the camera (UV)
// plane and passes through G(s, t) on the focal (ST) plane. The planes may be parallel (the
// usual slab) or in general position. With (u, v) fixed it is a perspective image, with (s, t)
// fixed an object image.
//
// Reverse mapping: free space (space is transparent and the region of interest free of
// occluders, so a ray is the same wherever along its line it starts): (u, v) and (s, t) are
// where the ray's line meets the two planes. nullopt when the line is parallel to a plane or
// the ray travels from the ST plane towards the UV plane.
class LightSlab final : public Rayset {
 public:
  static constexpr const char* kType = "light_slab";

  // Throws InputError when a plane is degenerate, the two are the same plane, or the lattice is
  // not 4D (u, v, s, t).
  LightSlab(const ParametricPlane& uv_plane, const ParametricPlane& st_plane, Lattice lattice);
  static LightSlab FromJson(const nlohmann::json& json);
  // Fig. 3-1: 4D continuous.
  static Taxonomy ClassTaxonomy();

  const ParametricPlane& uv_plane() const { return uv_plane_; }
  const ParametricPlane& st_plane() const { return st_plane_; }

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  // The direction is undefined where F(u, v) = G(s, t) (where the planes cross).
  Ray Support(const Params& u) const override;
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  ParametricPlane uv_plane_, st_plane_;
  Lattice lattice_;
};

}  // namespace rayset::raysets
