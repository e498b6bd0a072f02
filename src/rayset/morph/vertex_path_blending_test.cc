#include "rayset/morph/vertex_path_blending.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "rayset/core/error.h"

namespace rayset::morph {
namespace {

Polygon2 Transformed(const Polygon2& polygon, double angle_rad, const Point2& shift) {
  const Eigen::Rotation2Dd rotation(angle_rad);
  Polygon2 out;
  for (const Point2& p : polygon) out.push_back(rotation * p + shift);
  return out;
}

double MaxVertexDistance(const Polygon2& a, const Polygon2& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

// A non-convex arrow-like outline, centred near the origin.
const Polygon2 kArrow = {{-20, -8}, {6, -8}, {6, -18}, {24, 0}, {6, 18}, {6, 8}, {-20, 8}};

TEST(VertexPathBlendingTest, EndpointsAreTheReferences) {
  const Polygon2 b = Transformed(
      {{-15, -10}, {9, -6}, {8, -20}, {30, 2}, {4, 15}, {5, 9}, {-25, 6}}, 0.7, Point2(40, 12));
  EXPECT_LT(MaxVertexDistance(BlendPolygonVertexPaths(kArrow, b, 0), kArrow), 1e-9);
  EXPECT_LT(MaxVertexDistance(BlendPolygonVertexPaths(kArrow, b, 1), b), 1e-9);
}

// Closed form: a rotation by 100° about a moving centre has, at t, the rotation by t · 100°
// about the linearly moved centre; the vertex-wise linear blend shrinks the outline instead.
TEST(VertexPathBlendingTest, RigidMotionGivesRigidInBetweens) {
  const double angle = 100 * std::numbers::pi / 180;
  const Point2 shift(50, -30);
  const Polygon2 b = Transformed(kArrow, angle, shift);
  Point2 centroid_a = Point2::Zero();
  for (const Point2& p : kArrow) centroid_a += p / double(kArrow.size());
  for (double t : {0.25, 0.5, 0.8}) {
    // The rotation about the centroid at t: the centroid moves from c to R c + shift.
    const Point2 centroid_t =
        (1 - t) * centroid_a + t * (Eigen::Rotation2Dd(angle) * centroid_a + shift);
    Polygon2 expected;
    for (const Point2& p : kArrow)
      expected.push_back(Eigen::Rotation2Dd(t * angle) * (p - centroid_a) + centroid_t);
    EXPECT_LT(MaxVertexDistance(BlendPolygonVertexPaths(kArrow, b, t), expected), 1e-9)
        << "t = " << t;
  }
  Polygon2 linear;
  for (std::size_t i = 0; i < kArrow.size(); ++i) linear.push_back(0.5 * (kArrow[i] + b[i]));
  EXPECT_LT((linear[1] - linear[0]).norm(), 0.7 * (kArrow[1] - kArrow[0]).norm());
}

// A square turning into a rhombus of the same side: the turning angles change, the lengths do
// not, so every in-between keeps the side (the linear blend shortens it).
TEST(VertexPathBlendingTest, LengthsThatDoNotChangeAreKept) {
  const double side = 10, shear = 60 * std::numbers::pi / 180;
  const Polygon2 square = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  const Point2 up(side * std::cos(shear), side * std::sin(shear));
  const Polygon2 rhombus = {{0, 0}, {side, 0}, Point2(side, 0) + up, up};
  const Polygon2 mid = BlendPolygonVertexPaths(square, rhombus, 0.5);
  for (std::size_t i = 0; i < mid.size(); ++i)
    EXPECT_NEAR((mid[(i + 1) % 4] - mid[i]).norm(), side, 1e-9) << "edge " << i;
  EXPECT_LT((0.5 * (square[3] + rhombus[3]) - 0.5 * (square[0] + rhombus[0])).norm(), side - 0.3);
}

TEST(VertexPathBlendingTest, RejectsMismatchedPolygons) {
  EXPECT_THROW(BlendPolygonVertexPaths(kArrow, {{0, 0}, {1, 0}, {0, 1}}, 0.5), InputError);
  EXPECT_THROW(BlendPolygonVertexPaths({{0, 0}, {1, 0}}, {{0, 0}, {1, 0}}, 0.5), InputError);
}

}  // namespace
}  // namespace rayset::morph
