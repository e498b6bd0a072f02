#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rayset/core/attributes.h"
#include "rayset/core/ray.h"
#include "rayset/core/rayset.h"

namespace rayset::edit {

// Sec. 3.4.2: a re-shading filter changes the second mapping of the plenoptic function, the
// attributes A: U → T, and leaves the rays alone. A local filter L: U × T → T sees each
// sample's parameters (and, through the rayset's support function, its ray); a global filter
// G: T → T is the special case that ignores them.
class ReshadingFilter {
 public:
  virtual ~ReshadingFilter() = default;
  // The filter's name as the command line spells it: "gamma", "paint", …
  virtual std::string name() const = 0;
  // Rewrites the attributes of every sample of `rayset` in `store` (which must hold one entry
  // per lattice sample). Throws InputError when a channel the filter needs is missing.
  virtual void Apply(const Rayset& rayset, AttributeStore& store) const = 0;
};

using ReshadingFilterPtr = std::shared_ptr<const ReshadingFilter>;

// G: T → T on the colour channel (linear RGB triples), the same map for every sample.
class GlobalReshadingFilter : public ReshadingFilter {
 public:
  // Maps `count` RGB triples in place.
  virtual void Map(float* rgb, std::int64_t count) const = 0;

  void Apply(const Rayset& rayset, AttributeStore& store) const override;
};

// Gamma: c' = max(c, 0)^(1/γ), per channel; γ > 1 brightens the mid-tones.
class GammaFilter final : public GlobalReshadingFilter {
 public:
  // Throws InputError unless γ is finite and > 0.
  explicit GammaFilter(double gamma);
  std::string name() const override { return "gamma"; }
  void Map(float* rgb, std::int64_t count) const override;

 private:
  double inv_gamma_;
};

// Brightness and contrast about mid-grey: c' = (c − ½)·contrast + ½ + brightness, per channel.
class BrightnessContrastFilter final : public GlobalReshadingFilter {
 public:
  // Throws InputError unless both are finite and contrast >= 0.
  BrightnessContrastFilter(double brightness, double contrast);
  std::string name() const override { return "brightness-contrast"; }
  void Map(float* rgb, std::int64_t count) const override;

 private:
  float brightness_;
  float contrast_;
};

// A 3×3 colour matrix: c' = M c (rows of M give the output channels).
class ColorMatrixFilter final : public GlobalReshadingFilter {
 public:
  // Throws InputError unless every entry is finite.
  explicit ColorMatrixFilter(const Mat3& matrix);
  std::string name() const override { return "color-matrix"; }
  void Map(float* rgb, std::int64_t count) const override;

 private:
  Mat3 matrix_;
};

// A user lookup table, the same for each channel: entry i is the output for input i / (n − 1),
// linear in between; inputs are clamped to [0, 1].
class LookupTableFilter final : public GlobalReshadingFilter {
 public:
  // Throws InputError unless the table has at least 2 entries, all finite.
  explicit LookupTableFilter(std::vector<float> table);
  std::string name() const override { return "lut"; }
  void Map(float* rgb, std::int64_t count) const override;

 private:
  std::vector<float> table_;
};

// Applies `filters` to `store` in order.
void ApplyReshading(const std::vector<ReshadingFilterPtr>& filters, const Rayset& rayset,
                    AttributeStore& store);

// Throws InputError unless `store` holds one entry per sample of `rayset`.
void CheckStoreMatches(const Rayset& rayset, const AttributeStore& store, const std::string& who);

}  // namespace rayset::edit
