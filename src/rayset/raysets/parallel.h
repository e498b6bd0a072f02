#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/rayset.h"
#include "rayset/raysets/geometry.h"

namespace rayset::raysets {

// A parallel image (Eq. 3-6, Fig. 3-5b), what a scanner takes: every ray starts on the camera
// plane F(u, v) and points along the one viewing direction (θ0, φ0).
//
// Reverse mapping: free space (a ray is the same wherever along its line it starts), so a ray
// with the viewing direction (within kReverseAngleTolerance_rad) maps to where its line meets
// the camera plane; any other direction has no parameters here.
class ParallelImage final : public Rayset {
 public:
  static constexpr const char* kType = "parallel";

  // Throws InputError when the plane is degenerate, the viewing direction lies in the plane, or
  // the lattice is not 2D.
  ParallelImage(const ParametricPlane& camera_plane, double theta0_rad, double phi0_rad,
                Lattice lattice);
  static ParallelImage FromJson(const nlohmann::json& json);
  // Figs. 3-1, 3-2: 2D continuous, a planar image with multiple centres of projection.
  static Taxonomy ClassTaxonomy();

  const ParametricPlane& camera_plane() const { return plane_; }
  double theta0_rad() const { return theta0_rad_; }
  double phi0_rad() const { return phi0_rad_; }

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  ParametricPlane plane_;
  double theta0_rad_ = 0;
  double phi0_rad_ = 0;
  Vec3 direction_;  // the unit direction (θ0, φ0)
  Lattice lattice_;
};

}  // namespace rayset::raysets
