#include "rayset/edit/light_slab_filters.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "rayset/core/error.h"

namespace rayset::edit {
namespace {

// SplitMix64's finaliser: a bijective mix with good avalanche.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// The top 53 bits of `bits` as a uniform value in [−1, 1).
double UniformSigned(std::uint64_t bits) { return double(bits >> 11) * 0x1.0p-52 - 1.0; }

void CheckAxes(int a, int b, const char* what) {
  CheckInput(a >= 0 && b >= 0 && a != b, "{}: axes {} and {} must be distinct and >= 0", what, a,
             b);
}

}  // namespace

RandomFilter::RandomFilter(double k, std::uint64_t seed) : k_(k), seed_(seed) {
  CheckInput(std::isfinite(k) && k >= 0, "filter 'random': k must be finite and >= 0, not {}", k);
}

void RandomFilter::Apply(double* points, std::int64_t count, int dimension) const {
  for (std::int64_t i = 0; i < count; ++i) {
    double* p = points + i * dimension;
    // The hash of the whole point, before any coordinate moves.
    std::uint64_t h = Mix(seed_);
    for (int d = 0; d < dimension; ++d) h = Mix(h ^ std::bit_cast<std::uint64_t>(p[d]));
    for (int d = 0; d < dimension; ++d) p[d] += k_ * UniformSigned(Mix(h + std::uint64_t(d) + 1));
  }
}

WideObjectAngleFilter::WideObjectAngleFilter(double k) : k_(k) {
  CheckInput(std::isfinite(k), "filter 'wide-angle': k must be finite, not {}", k);
}

void WideObjectAngleFilter::Apply(double* points, std::int64_t count, int dimension) const {
  for (std::int64_t i = 0; i < count; ++i) {
    double* p = points + i * dimension;
    p[kSlabU] += k_ * p[kSlabS];
    p[kSlabV] += k_ * p[kSlabT];
  }
}

RippleFilter::RippleFilter(std::string name, double k, double lambda, int target_axis,
                           int source_axis)
    : name_(std::move(name)), k_(k), lambda_(lambda), target_(target_axis), source_(source_axis) {
  CheckInput(std::isfinite(k), "filter '{}': k must be finite, not {}", name_, k);
  CheckInput(std::isfinite(lambda) && lambda > 0, "filter '{}': lambda must be > 0, not {}", name_,
             lambda);
  CheckAxes(target_, source_, name_.c_str());
}

int RippleFilter::min_dimension() const { return std::max(target_, source_) + 1; }

void RippleFilter::Apply(double* points, std::int64_t count, int dimension) const {
  const double inv_lambda = 1.0 / lambda_;
  for (std::int64_t i = 0; i < count; ++i) {
    double* p = points + i * dimension;
    p[target_] += k_ * std::sin(p[source_] * inv_lambda);
  }
}

CircularRippleFilter::CircularRippleFilter(double k, double lambda, double center_a,
                                           double center_b, int axis_a, int axis_b)
    : k_(k),
      lambda_(lambda),
      center_a_(center_a),
      center_b_(center_b),
      axis_a_(axis_a),
      axis_b_(axis_b) {
  CheckInput(std::isfinite(k), "filter 'ripple-circular': k must be finite, not {}", k);
  CheckInput(std::isfinite(lambda) && lambda > 0,
             "filter 'ripple-circular': lambda must be > 0, not {}", lambda);
  CheckInput(std::isfinite(center_a) && std::isfinite(center_b),
             "filter 'ripple-circular': the centre must be finite");
  CheckAxes(axis_a_, axis_b_, "filter 'ripple-circular'");
}

int CircularRippleFilter::min_dimension() const { return std::max(axis_a_, axis_b_) + 1; }

void CircularRippleFilter::Apply(double* points, std::int64_t count, int dimension) const {
  const double inv_lambda = 1.0 / lambda_;
  for (std::int64_t i = 0; i < count; ++i) {
    double* p = points + i * dimension;
    const double r = std::hypot(p[axis_a_] - center_a_, p[axis_b_] - center_b_);
    const double offset = k_ * std::sin(r * inv_lambda);
    p[axis_a_] += offset;
    p[axis_b_] += offset;
  }
}

}  // namespace rayset::edit
