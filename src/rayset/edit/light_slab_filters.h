#pragma once

#include <cstdint>
#include <string>

#include "rayset/edit/distortion_filter.h"

namespace rayset::edit {

// The coordinates of a light slab's parameter point (Eq. 3-10): (u, v) on the camera plane,
// (s, t) on the focal plane, in this order.
inline constexpr int kSlabU = 0;
inline constexpr int kSlabV = 1;
inline constexpr int kSlabS = 2;
inline constexpr int kSlabT = 3;

// Eq. 3-13: every coordinate moves by k·U, U uniform in [−1, 1) and drawn independently per
// coordinate. U is a hash of `seed` and the point, so D is a function (the same point always
// moves the same way) and renderings are deterministic for any thread count; neighbouring
// points move independently, which blurs the rendered image.
class RandomFilter final : public DistortionFilter {
 public:
  // Throws InputError unless k is finite and >= 0.
  RandomFilter(double k, std::uint64_t seed);

  std::string name() const override { return "random"; }
  int min_dimension() const override { return 1; }
  void Apply(double* points, std::int64_t count, int dimension) const override;

  double k() const { return k_; }
  std::uint64_t seed() const { return seed_; }

 private:
  double k_;
  std::uint64_t seed_;
};

// Eq. 3-14, the wide object angle filter: u' = u + k s, v' = v + k t. Rays through the top of
// the focal plane start higher on the camera plane (k > 0), so an object's top and bottom show
// together.
class WideObjectAngleFilter final : public DistortionFilter {
 public:
  // Throws InputError unless k is finite.
  explicit WideObjectAngleFilter(double k);

  std::string name() const override { return "wide-angle"; }
  int min_dimension() const override { return 4; }
  void Apply(double* points, std::int64_t count, int dimension) const override;

  double k() const { return k_; }

 private:
  double k_;
};

// A ripple along one coordinate driven by another: p[target] += k sin(p[source] / λ).
// Eq. 3-15 (horizontal ripple, "ripple-h") is target s, source t; Eq. 3-16 (vertical ripple,
// "ripple-v", stronger away from the focal plane) is target v, source t.
class RippleFilter final : public DistortionFilter {
 public:
  // Throws InputError unless k is finite, λ is finite and > 0, and the axes are distinct and
  // non-negative.
  RippleFilter(std::string name, double k, double lambda, int target_axis, int source_axis);

  static RippleFilter Horizontal(double k, double lambda) {
    return RippleFilter("ripple-h", k, lambda, kSlabS, kSlabT);
  }
  static RippleFilter Vertical(double k, double lambda) {
    return RippleFilter("ripple-v", k, lambda, kSlabV, kSlabT);
  }

  std::string name() const override { return name_; }
  int min_dimension() const override;
  void Apply(double* points, std::int64_t count, int dimension) const override;

  double k() const { return k_; }
  double lambda() const { return lambda_; }

 private:
  std::string name_;
  double k_;
  double lambda_;
  int target_;
  int source_;
};

// Eq. 3-17, the circular ripple: with r = √((s − s0)² + (t − t0)²),
// s' = s + k sin(r / λ) and t' = t + k sin(r / λ) (both coordinates move by the same amount,
// as the thesis writes it). The thesis's centre is the origin of the (s, t) plane, (s0, t0) =
// (0, 0); `axis_a`, `axis_b` pick the two coordinates (s, t for a light slab).
class CircularRippleFilter final : public DistortionFilter {
 public:
  // Throws InputError unless k, λ > 0 and the centre are finite and the axes are distinct.
  CircularRippleFilter(double k, double lambda, double center_a = 0, double center_b = 0,
                       int axis_a = kSlabS, int axis_b = kSlabT);

  std::string name() const override { return "ripple-circular"; }
  int min_dimension() const override;
  void Apply(double* points, std::int64_t count, int dimension) const override;

  double k() const { return k_; }
  double lambda() const { return lambda_; }

 private:
  double k_;
  double lambda_;
  double center_a_;
  double center_b_;
  int axis_a_;
  int axis_b_;
};

}  // namespace rayset::edit
