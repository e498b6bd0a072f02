#include "rayset/edit/light_slab_filters.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::edit {
namespace {

// Points of a light slab's (u, v, s, t) space spread over [-2, 2]^4.
std::vector<Params> SlabPoints(int count) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-2, 2);
  std::vector<Params> points;
  for (int i = 0; i < count; ++i) {
    Params u(4);
    for (int d = 0; d < 4; ++d) u[d] = coordinate(rng);
    points.push_back(u);
  }
  return points;
}

TEST(RandomFilterTest, MovesEachCoordinateByAtMostK) {
  const RandomFilter filter(0.3, 42);
  for (const Params& u : SlabPoints(2000)) {
    const Params moved = filter(u);
    for (int d = 0; d < 4; ++d) EXPECT_LE(std::abs(moved[d] - u[d]), 0.3);
  }
}

TEST(RandomFilterTest, IsAFunctionOfThePointAndTheSeed) {
  const RandomFilter filter(0.3, 42), same(0.3, 42), other(0.3, 43);
  int differ = 0;
  for (const Params& u : SlabPoints(100)) {
    EXPECT_EQ(filter(u), same(u));
    EXPECT_EQ(filter(u), filter(u));
    differ += filter(u) != other(u);
  }
  EXPECT_EQ(differ, 100);
}

// Eq. 3-13 with U uniform in [-1, 1): each offset has mean 0 and variance k²/3, and the offsets
// of different coordinates are uncorrelated.
TEST(RandomFilterTest, OffsetsAreUniformAndIndependent) {
  const double k = 0.5;
  const RandomFilter filter(k, 3);
  const std::vector<Params> points = SlabPoints(40000);
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  Eigen::Matrix4d products = Eigen::Matrix4d::Zero();
  for (const Params& u : points) {
    const Eigen::Vector4d offset = (filter(u) - u) / k;
    sum += offset;
    products += offset * offset.transpose();
  }
  const double n = double(points.size());
  const Eigen::Vector4d mean = sum / n;
  const Eigen::Matrix4d covariance = products / n - mean * mean.transpose();
  for (int d = 0; d < 4; ++d) {
    EXPECT_NEAR(mean[d], 0, 0.02);
    EXPECT_NEAR(covariance(d, d), 1.0 / 3, 0.01);
    for (int e = 0; e < d; ++e) EXPECT_NEAR(covariance(d, e), 0, 0.01);
  }
}

TEST(RandomFilterTest, ZeroStrengthIsTheIdentity) {
  const RandomFilter filter(0, 1);
  for (const Params& u : SlabPoints(10)) EXPECT_EQ(filter(u), u);
  EXPECT_THROW(RandomFilter(-1, 1), InputError);
}

TEST(WideObjectAngleFilterTest, MatchesEquation3_14) {
  const double k = 0.7;
  const WideObjectAngleFilter filter(k);
  for (const Params& p : SlabPoints(50)) {
    const Params q = filter(p);
    EXPECT_DOUBLE_EQ(q[kSlabU], p[kSlabU] + k * p[kSlabS]);
    EXPECT_DOUBLE_EQ(q[kSlabV], p[kSlabV] + k * p[kSlabT]);
    EXPECT_EQ(q[kSlabS], p[kSlabS]);
    EXPECT_EQ(q[kSlabT], p[kSlabT]);
  }
}

TEST(RippleFilterTest, HorizontalMatchesEquation3_15) {
  const double k = 0.2, lambda = 0.3;
  const RippleFilter filter = RippleFilter::Horizontal(k, lambda);
  EXPECT_EQ(filter.name(), "ripple-h");
  for (const Params& p : SlabPoints(50)) {
    const Params q = filter(p);
    EXPECT_EQ(q[kSlabU], p[kSlabU]);
    EXPECT_EQ(q[kSlabV], p[kSlabV]);
    EXPECT_NEAR(q[kSlabS], p[kSlabS] + k * std::sin(p[kSlabT] / lambda), 1e-12);
    EXPECT_EQ(q[kSlabT], p[kSlabT]);
  }
}

TEST(RippleFilterTest, VerticalMatchesEquation3_16) {
  const double k = 0.4, lambda = 0.05;
  const RippleFilter filter = RippleFilter::Vertical(k, lambda);
  EXPECT_EQ(filter.name(), "ripple-v");
  for (const Params& p : SlabPoints(50)) {
    const Params q = filter(p);
    EXPECT_EQ(q[kSlabU], p[kSlabU]);
    EXPECT_NEAR(q[kSlabV], p[kSlabV] + k * std::sin(p[kSlabT] / lambda), 1e-12);
    EXPECT_EQ(q[kSlabS], p[kSlabS]);
    EXPECT_EQ(q[kSlabT], p[kSlabT]);
  }
}

TEST(RippleFilterTest, RejectsBadParameters) {
  EXPECT_THROW(RippleFilter::Horizontal(1, 0), InputError);
  EXPECT_THROW(RippleFilter::Horizontal(1, -2), InputError);
  EXPECT_THROW(RippleFilter::Horizontal(NAN, 1), InputError);
  EXPECT_THROW(RippleFilter("r", 1, 1, 2, 2), InputError);
  // Applied to a 2D point, a slab ripple names a coordinate that is not there.
  EXPECT_THROW(RippleFilter::Horizontal(1, 1)(Params::Zero(2)), InputError);
}

TEST(CircularRippleFilterTest, MatchesEquation3_17) {
  const double k = 0.1, lambda = 0.2;
  const CircularRippleFilter filter(k, lambda);
  for (const Params& p : SlabPoints(50)) {
    const Params q = filter(p);
    const double r = std::sqrt(p[kSlabS] * p[kSlabS] + p[kSlabT] * p[kSlabT]);
    EXPECT_EQ(q[kSlabU], p[kSlabU]);
    EXPECT_EQ(q[kSlabV], p[kSlabV]);
    EXPECT_NEAR(q[kSlabS], p[kSlabS] + k * std::sin(r / lambda), 1e-12);
    EXPECT_NEAR(q[kSlabT], p[kSlabT] + k * std::sin(r / lambda), 1e-12);
  }
}

TEST(CircularRippleFilterTest, MovedCentreAndAxes) {
  const CircularRippleFilter filter(0.5, 1.0, 3, 4, 0, 1);
  Params p(2);
  p << 3 + 0.6, 4 + 0.8;  // r = 1
  const Params q = filter(p);
  EXPECT_NEAR(q[0], p[0] + 0.5 * std::sin(1.0), 1e-12);
  EXPECT_NEAR(q[1], p[1] + 0.5 * std::sin(1.0), 1e-12);
  // The centre itself does not move.
  Params centre(2);
  centre << 3, 4;
  EXPECT_EQ(filter(centre), centre);
}

}  // namespace
}  // namespace rayset::edit
