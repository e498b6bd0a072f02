#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/rayset.h"
#include "rayset/raysets/geometry.h"

namespace rayset::raysets {

// An object image (Eq. 3-7, Fig. 3-5c): every ray starts on the camera plane F(u, v) and passes
// through the object centre O. Its rays start at different points, so unlike a perspective
// image it has multiple centres of projection, and it samples the side of a surface that faces
// the plane.
//
// Reverse mapping: free space, so a ray whose line passes through O (within
// kReverseAngleTolerance_rad as seen from the plane) and points from the plane towards O maps to
// where its line meets the plane; other rays have no parameters here.
class ObjectImage final : public Rayset {
 public:
  static constexpr const char* kType = "object_image";

  // Throws InputError when the plane is degenerate, O lies on it, or the lattice is not 2D.
  ObjectImage(const ParametricPlane& camera_plane, const Vec3& object_center, Lattice lattice);
  static ObjectImage FromJson(const nlohmann::json& json);
  // Figs. 3-1, 3-2: 2D continuous, a planar image with multiple centres of projection.
  static Taxonomy ClassTaxonomy();

  const ParametricPlane& camera_plane() const { return plane_; }
  const Vec3& object_center() const { return object_center_; }

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  ParametricPlane plane_;
  Vec3 object_center_;
  Lattice lattice_;
};

}  // namespace rayset::raysets
