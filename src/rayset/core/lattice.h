#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rayset {

// The largest parameter space of a rayset: the 5D plenoptic model itself.
constexpr int kMaxRaysetDimension = 5;
// A point U of a rayset's parameter space.
using Params = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRaysetDimension, 1>;

// One axis of a regular sampling lattice: sample k (0 <= k < count) sits at first + k · step.
// A periodic axis (an angle) wraps around after count samples.
struct LatticeAxis {
  std::string name;
  int count = 1;
  double first = 0;
  double step = 1;
  bool periodic = false;

  double Value(int k) const { return first + k * step; }
  // The continuous sample index of `value` (Value's inverse); wrapped into [0, count) on a
  // periodic axis.
  double Index(double value) const;
};

// The sampling lattice of a parameter space U: the product of its axes. Samples are stored
// with the first axis varying fastest.
class Lattice {
 public:
  Lattice() = default;
  // Throws InputError when an axis has no samples or a zero or non-finite step.
  explicit Lattice(std::vector<LatticeAxis> axes);

  int dimension() const { return int(axes_.size()); }
  const std::vector<LatticeAxis>& axes() const { return axes_; }
  const LatticeAxis& axis(int i) const { return axes_[i]; }
  std::int64_t size() const { return size_; }

  // Parameters of the sample with the given linear index.
  Params ParamsAt(std::int64_t index) const;
  // Per-axis integer indices of a linear index, and back.
  std::vector<int> Unflatten(std::int64_t index) const;
  std::int64_t Flatten(const std::vector<int>& indices) const;
  // Continuous per-axis indices of a parameter point.
  Params ContinuousIndex(const Params& u) const;

 private:
  std::vector<LatticeAxis> axes_;
  std::int64_t size_ = 0;
};

}  // namespace rayset
