#include "rayset/core/lattice.h"

#include <cmath>

#include "rayset/core/error.h"
#include "rayset/core/limits.h"

namespace rayset {

double LatticeAxis::Index(double value) const {
  const double index = (value - first) / step;
  if (!periodic) return index;
  const double wrapped = std::fmod(index, count);
  return wrapped < 0 ? wrapped + count : wrapped;
}

Lattice::Lattice(std::vector<LatticeAxis> axes) : axes_(std::move(axes)) {
  CheckInput(!axes_.empty() && int(axes_.size()) <= kMaxRaysetDimension,
             "a parameter space has 1 to {} dimensions, not {}", kMaxRaysetDimension, axes_.size());
  size_ = 1;
  for (const LatticeAxis& axis : axes_) {
    CheckInput(axis.count > 0, "lattice axis '{}' has {} samples", axis.name, axis.count);
    CheckInput(std::isfinite(axis.first) && std::isfinite(axis.step) && axis.step != 0,
               "lattice axis '{}' has first {} and step {}", axis.name, axis.first, axis.step);
    // Checked before multiplying: the product must not overflow.
    CheckInput(size_ <= kMaxLatticeSamples / axis.count,
               "a lattice with axis '{}' of {} samples exceeds the limit of 2^40 samples",
               axis.name, axis.count);
    size_ *= axis.count;
  }
}

std::vector<int> Lattice::Unflatten(std::int64_t index) const {
  std::vector<int> indices(axes_.size());
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    indices[i] = int(index % axes_[i].count);
    index /= axes_[i].count;
  }
  return indices;
}

std::int64_t Lattice::Flatten(const std::vector<int>& indices) const {
  std::int64_t index = 0;
  for (int i = dimension() - 1; i >= 0; --i) index = index * axes_[i].count + indices[i];
  return index;
}

Params Lattice::ParamsAt(std::int64_t index) const {
  Params u(dimension());
  for (int i = 0; i < dimension(); ++i) {
    u[i] = axes_[i].Value(int(index % axes_[i].count));
    index /= axes_[i].count;
  }
  return u;
}

Params Lattice::ContinuousIndex(const Params& u) const {
  Params index(dimension());
  for (int i = 0; i < dimension(); ++i) index[i] = axes_[i].Index(u[i]);
  return index;
}

}  // namespace rayset
