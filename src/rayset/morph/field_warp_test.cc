#include "rayset/morph/field_warp.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "rayset/morph/random_star_testing.h"

#include "rayset/core/error.h"

namespace rayset::morph {
namespace {

using testing::RandomStar;

TEST(FieldWarpTest, SegmentsMovedRigidlyGiveThatMotion) {
  // Beier–Neely keeps (u, v) of every segment; when all segments move by one rotation and
  // translation, every point moves by it.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(0, 100);
  const double angle = 0.4;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Point2 shift(7, -3);
  std::vector<Segment2> destination, source;
  for (int i = 0; i < 5; ++i) {
    destination.push_back({Point2(coord(rng), coord(rng)), Point2(coord(rng), coord(rng))});
    source.push_back(
        {rotation * destination.back().p + shift, rotation * destination.back().q + shift});
  }
  const FieldWarp warp(destination, source, {});
  for (int i = 0; i < 50; ++i) {
    const Point2 x(coord(rng), coord(rng));
    EXPECT_LT((warp.Map(x) - (rotation * x + shift)).norm(), 1e-9);
  }
}

TEST(FieldWarpTest, PointsOnASegmentFollowIt) {
  const std::vector<Segment2> destination = {
      {{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}, {{0, 5}, {3, 8}}};
  const std::vector<Segment2> source = {{{2, 1}, {14, 3}}, {{14, 3}, {11, 12}}, {{1, 6}, {4, 10}}};
  const FieldWarp warp(destination, source, {});
  EXPECT_LT((warp.Map(Point2(10, 0)) - Point2(14, 3)).norm(), 1e-3);  // a shared vertex
  EXPECT_LT((warp.Map(Point2(5, 0)) - Point2(8, 2)).norm(), 1e-3);    // a segment's midpoint
}

TEST(FieldWarpTest, RejectsBadOptions) {
  FieldWarpOptions options;
  options.a_px = 0;
  EXPECT_THROW(options.Check(), InputError);
  options = {};
  options.p = 2;
  EXPECT_THROW(options.Check(), InputError);
}

// Eq. 4-15: h ∈ R_m ⇒ W_0(h) ∈ R_m^0 and W_1(h) ∈ R_m^1, for non-convex regions with holes and
// extra features, at in-between frames of several t.
TEST(RegionWarpTest, PointsInsideTheRegionStayInsideEq415) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 5 + trial % 8, n_hole = 3 + trial % 4;
    PolygonWithHoles a{RandomStar(rng, Point2(50, 50), 15, 45, n), {}};
    PolygonWithHoles b{RandomStar(rng, Point2(60, 45), 10, 50, n), {}};
    if (trial % 2 == 0) {
      a.holes.push_back(RandomStar(rng, Point2(50, 50), 3, 12, n_hole));
      b.holes.push_back(RandomStar(rng, Point2(60, 45), 3, 8, n_hole));
    }
    const std::vector<Segment2> features_a = {{{40, 50}, {60, 48}}};
    const std::vector<Segment2> features_b = {{{52, 40}, {62, 55}}};
    MorphRegion region{"r", 0, a, b, features_a, features_b};
    for (double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
      const PolygonWithHoles shape = region.ShapeAt(t);
      const std::vector<Segment2> features = region.FeaturesAt(t);
      const RegionWarp w0(shape, features, a, features_a, {});
      const RegionWarp w1(shape, features, b, features_b, {});
      int tested = 0;
      while (tested < 200) {
        const Point2 h(110 * unit(rng) - 5, 110 * unit(rng) - 5);
        if (!shape.Contains(h)) continue;
        ++tested;
        ASSERT_TRUE(a.Contains(w0.Map(h))) << "trial " << trial << " t " << t;
        ASSERT_TRUE(b.Contains(w1.Map(h))) << "trial " << trial << " t " << t;
      }
    }
  }
}

TEST(RegionWarpTest, IdentityWhenDestinationIsTheSource) {
  std::mt19937 rng(5);
  const PolygonWithHoles shape{RandomStar(rng, Point2(20, 20), 5, 15, 7), {}};
  const RegionWarp warp(shape, {}, shape, {}, {});
  EXPECT_LT((warp.Map(Point2(20.3, 19.1)) - Point2(20.3, 19.1)).norm(), 1e-9);
}

}  // namespace
}  // namespace rayset::morph
