#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/camera.h"
#include "rayset/core/rayset.h"

namespace rayset::raysets {

// A perspective image (Eq. 3-4, Fig. 3-5a): every ray starts at the centre of projection C and
// points along d + s·p + t·q, where (s, t) are continuous pixel coordinates (the centre of pixel
// (i, j) is (i + 0.5, j + 0.5)), d is the direction to the pixel origin (0, 0) and p, q are the
// world steps of one pixel along the rows and the columns.
//
// The support function is the ideal, distortion-free pinhole: the pixels of a camera with lens
// distortion are samples of this rayset only after undistortion (FromCamera refuses such a
// camera rather than silently ignoring its k1, k2, p1, p2).
//
// Reverse mapping: single centre of projection, so a ray is identified by its direction alone
// (the sub-space assumption of a panorama viewer: the viewer stays at C, or the scene is far).
class PerspectiveImage final : public Rayset {
 public:
  static constexpr const char* kType = "perspective";

  // Throws InputError when a vector is not finite or d, p, q are dependent, or the lattice is
  // not 2D.
  PerspectiveImage(const Vec3& center, const Vec3& d, const Vec3& p, const Vec3& q,
                   Lattice lattice);
  // p = R (1/fx, 0, 0), q = R (0, 1/fy, 0), d = R (−cx/fx, −cy/fy, 1) with R the camera's
  // world-from-camera rotation, so that d + s·p + t·q is the camera's ray through pixel (s, t);
  // the lattice holds the pixel centres. Throws InputError for a camera with lens distortion.
  static PerspectiveImage FromCamera(const PinholeCamera& camera);
  // The lattice of pixel centres of a width × height image: s = i + 0.5, t = j + 0.5.
  static Lattice PixelLattice(int width, int height);
  static PerspectiveImage FromJson(const nlohmann::json& json);
  // Figs. 3-1, 3-2: 2D continuous, a planar image with a single centre of projection.
  static Taxonomy ClassTaxonomy();

  const Vec3& center() const { return center_; }
  const Vec3& d() const { return d_; }
  const Vec3& p() const { return p_; }
  const Vec3& q() const { return q_; }

  std::string type() const override { return kType; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override;
  // nullopt for a direction on or behind the image plane's horizon.
  std::optional<Params> Reverse(const Ray& ray) const override;
  Taxonomy taxonomy() const override { return ClassTaxonomy(); }
  nlohmann::json ToJson() const override;

 private:
  Vec3 center_, d_, p_, q_;
  // The inverse of the matrix [p q d], for the reverse mapping.
  Mat3 pqd_inverse_;
  Lattice lattice_;
};

}  // namespace rayset::raysets
