#pragma once

#include <string>
#include <vector>

#include "rayset/core/lattice.h"
#include "rayset/edit/reshading_filter.h"

namespace rayset::edit {

// A box in a rayset's parameter space: lo[i] <= u[i] <= hi[i] on every axis (±inf leaves an
// axis unbounded). On a light slab, bounds on s and t alone select a region of the focal plane
// as seen from every camera.
struct ParamRegion {
  Params lo;
  Params hi;

  // The whole of a `dimension`-dimensional U.
  static ParamRegion Everything(int dimension);
  bool Contains(const Params& u) const;
  // Throws InputError unless the region has `dimension` coordinates and lo <= hi.
  void Check(int dimension, const std::string& who) const;
};

// Local re-shading, paint: inside `region`, c' = (1 − α) c + α·paint.
class PaintFilter final : public ReshadingFilter {
 public:
  // Throws InputError unless the colour is finite and α is in [0, 1].
  PaintFilter(ParamRegion region, const Vec3& paint_rgb, double opacity);
  std::string name() const override { return "paint"; }
  void Apply(const Rayset& rayset, AttributeStore& store) const override;

 private:
  ParamRegion region_;
  Vec3 paint_rgb_;
  double opacity_;
};

// Local re-shading, cut-out: the samples inside `region` lose what they saw. Their colour
// becomes `background_rgb`, and the channels that describe a surface become "none": depth
// +inf, normal 0, object id −1 (those that the store holds).
class CutOutFilter final : public ReshadingFilter {
 public:
  // Throws InputError unless the colour is finite.
  CutOutFilter(ParamRegion region, const Vec3& background_rgb);
  std::string name() const override { return "cut"; }
  void Apply(const Rayset& rayset, AttributeStore& store) const override;

 private:
  ParamRegion region_;
  Vec3 background_rgb_;
};

// Local re-shading, relighting with a point light. Each sample's surface point comes from its
// ray S(u) and stored depth: p = origin + depth · direction. With stored normals n (turned to
// face the ray's origin),
//   c' = c ⊙ (ambient + light_rgb · max(0, n · l) / |L − p|²),   l = (L − p) / |L − p|;
// without normals the cosine is left out (1). Samples with no surface (depth +inf) keep their
// colour. Needs the depth channel.
struct RelightOptions {
  // World position L of the light.
  Vec3 position = Vec3::Zero();
  // Radiant intensity of the light per channel (colour · power, in colour · distance² units).
  Vec3 light_rgb = Vec3::Ones();
  // Share of the stored colour kept regardless of the light.
  double ambient = 0.5;

  // Throws InputError unless everything is finite and ambient, light_rgb >= 0.
  void Check() const;
};

class RelightFilter final : public ReshadingFilter {
 public:
  explicit RelightFilter(const RelightOptions& options);
  std::string name() const override { return "relight"; }
  void Apply(const Rayset& rayset, AttributeStore& store) const override;

 private:
  RelightOptions options_;
};

}  // namespace rayset::edit
