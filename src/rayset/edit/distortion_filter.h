#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rayset/core/lattice.h"

namespace rayset::edit {

// Sec. 3.4.1: a distortion filter D: U → U maps a rayset's parameter space to itself. It
// changes the first mapping of the plenoptic function (which ray a parameter point stands for)
// and leaves the attributes alone, so applying it before the attribute lookup warps the
// rendered images.
//
// Filters work on batches so that a renderer pays one virtual call per row of pixels, not per
// pixel.
class DistortionFilter {
 public:
  virtual ~DistortionFilter() = default;

  // The filter's name as the command line spells it: "random", "ripple-h", …
  virtual std::string name() const = 0;
  // The smallest dimension of U the filter applies to (it reads and writes coordinates
  // 0 … min_dimension() − 1 only).
  virtual int min_dimension() const = 0;
  // Maps `count` points of a `dimension`-dimensional U, stored one after another, in place.
  // The caller guarantees dimension >= min_dimension().
  virtual void Apply(double* points, std::int64_t count, int dimension) const = 0;

  // D(u) for a single point; throws InputError when u has fewer than min_dimension()
  // coordinates.
  Params operator()(const Params& u) const;
};

using DistortionFilterPtr = std::shared_ptr<const DistortionFilter>;

// D_n ∘ … ∘ D_1: applies `filters` in the order given. An empty list is the identity.
class ComposedFilter final : public DistortionFilter {
 public:
  explicit ComposedFilter(std::vector<DistortionFilterPtr> filters);

  std::string name() const override;
  int min_dimension() const override;
  void Apply(double* points, std::int64_t count, int dimension) const override;

  const std::vector<DistortionFilterPtr>& filters() const { return filters_; }

 private:
  std::vector<DistortionFilterPtr> filters_;
};

// Throws InputError, naming the filter, unless it applies to a `dimension`-dimensional U.
void CheckFilterDimension(const DistortionFilter& filter, int dimension);

}  // namespace rayset::edit
