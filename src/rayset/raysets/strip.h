#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/rayset.h"
#include "rayset/raysets/strip_path.h"

namespace rayset::raysets {

// An image taken by a strip camera (Eq. 3-9, Fig. 3-9), Rademacher and Bishop's
// multiple-centre-of-projection image: column u is a one-pixel strip seen from C(u), the ray
// (u, v) points along d(u) + v · k(u).
//
// Reverse mapping: free space, by a 1D search over u. A ray is one of the image's when its line
// passes through C(u) for some u and its direction lies in that strip's fan d(u) + v · k(u) with
// a positive multiple. The search scans the u range (the lattice's extent plus one step either
// side, or the full turn of a periodic axis) for minima of the distance from C(u) to the line,
// refines each by Gauss-Newton, and accepts the best candidate whose distance and fan angle are
// within kReverseAngleTolerance_rad (the distance relative to the distance to C(u), or to 1).
class StripImage final : public Rayset {
 public:
  static constexpr const char* kType = "strip";

  // Throws InputError when the path is null, the lattice is not 2D (u, v), or a periodic u axis
  // does not span 2π.
  StripImage(std::shared_ptr<const StripPath> path, Lattice lattice);
  static StripImage FromJson(const nlohmann::json& json);
  // Figs. 3-1, 3-2: 2D continuous, a multiple-centre-of-projection image.
  static Taxonomy ClassTaxonomy();

  const StripPath& path() const { return *path_; }

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  std::shared_ptr<const StripPath> path_;
  Lattice lattice_;
};

}  // namespace rayset::raysets
