#include "rayset/edit/distortion_filter.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/edit/light_slab_filters.h"

namespace rayset::edit {
namespace {

Params Point(double u, double v, double s, double t) {
  Params p(4);
  p << u, v, s, t;
  return p;
}

TEST(ComposedFilterTest, AppliesFiltersInOrder) {
  const double k = 0.5, a = 0.2, lambda = 0.7;
  const auto wide = std::make_shared<WideObjectAngleFilter>(k);
  const auto ripple = std::make_shared<RippleFilter>(RippleFilter::Horizontal(a, lambda));
  const Params p = Point(0.1, -0.3, 0.8, 1.1);

  // Ripple after wide-angle: u moves by k·s with the original s.
  const ComposedFilter wide_then_ripple({wide, ripple});
  const Params q = wide_then_ripple(p);
  EXPECT_NEAR(q[0], p[0] + k * p[2], 1e-12);
  EXPECT_NEAR(q[2], p[2] + a * std::sin(p[3] / lambda), 1e-12);

  // Wide-angle after ripple: u moves by k·s with the rippled s.
  const ComposedFilter ripple_then_wide({ripple, wide});
  const Params r = ripple_then_wide(p);
  EXPECT_NEAR(r[0], p[0] + k * (p[2] + a * std::sin(p[3] / lambda)), 1e-12);
  EXPECT_NEAR(r[1], p[1] + k * p[3], 1e-12);
  EXPECT_EQ(wide_then_ripple.name(), "wide-angle+ripple-h");
}

TEST(ComposedFilterTest, EmptyCompositionIsTheIdentity) {
  const ComposedFilter identity({});
  const Params p = Point(1, 2, 3, 4);
  EXPECT_EQ(identity(p), p);
  EXPECT_EQ(identity.min_dimension(), 1);
}

TEST(ComposedFilterTest, NeedsTheLargestDimensionOfItsParts) {
  const ComposedFilter filter(
      {std::make_shared<RandomFilter>(0.1, 1), std::make_shared<WideObjectAngleFilter>(1)});
  EXPECT_EQ(filter.min_dimension(), 4);
  EXPECT_THROW(CheckFilterDimension(filter, 3), InputError);
  EXPECT_NO_THROW(CheckFilterDimension(filter, 4));
  EXPECT_THROW(ComposedFilter({nullptr}), InputError);
}

TEST(DistortionFilterTest, BatchMatchesPointByPoint) {
  const CircularRippleFilter filter(0.3, 0.4);
  std::vector<double> batch;
  std::vector<Params> points;
  for (int i = 0; i < 20; ++i) {
    points.push_back(Point(i * 0.1, -i * 0.2, std::sin(i), std::cos(i)));
    batch.insert(batch.end(), points.back().data(), points.back().data() + 4);
  }
  filter.Apply(batch.data(), 20, 4);
  for (int i = 0; i < 20; ++i)
    for (int d = 0; d < 4; ++d) EXPECT_EQ(batch[4 * i + d], filter(points[i])[d]);
}

}  // namespace
}  // namespace rayset::edit
