#include "rayset/morph/vertex_path_blending.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "rayset/core/error.h"

namespace rayset::morph {
namespace {

// The angle in (−π, π] equal to `angle` modulo 2π.
double WrapAngle(double angle) {
  const double two_pi = 2 * std::numbers::pi;
  angle = std::fmod(angle, two_pi);
  if (angle <= -std::numbers::pi) angle += two_pi;
  if (angle > std::numbers::pi) angle -= two_pi;
  return angle;
}

// Edge i runs from vertex i to vertex i + 1 (the last one back to vertex 0).
Point2 Edge(const Polygon2& polygon, std::size_t i) {
  return polygon[(i + 1) % polygon.size()] - polygon[i];
}

double Direction(const Point2& v) { return std::atan2(v.y(), v.x()); }

Point2 Centroid(const Polygon2& polygon) {
  Point2 sum = Point2::Zero();
  for (const Point2& p : polygon) sum += p;
  return sum / double(polygon.size());
}

}  // namespace

Polygon2 BlendPolygonVertexPaths(const Polygon2& a, const Polygon2& b, double t) {
  CheckInput(a.size() == b.size() && a.size() >= 3,
             "vertex-path blending needs two polygons of the same vertex count >= 3 ({} and {})",
             a.size(), b.size());
  const std::size_t n = a.size();
  // Edge directions at t: the first edge's turns the shorter way, each next one adds the
  // interpolated turning angle at its start vertex.
  std::vector<Point2> direction(n);
  std::vector<double> length(n), weight(n);
  double angle =
      Direction(Edge(a, 0)) + t * WrapAngle(Direction(Edge(b, 0)) - Direction(Edge(a, 0)));
  double mean_length = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const double turn_a = WrapAngle(Direction(Edge(a, i)) - Direction(Edge(a, i - 1)));
      const double turn_b = WrapAngle(Direction(Edge(b, i)) - Direction(Edge(b, i - 1)));
      angle += (1 - t) * turn_a + t * turn_b;
    }
    direction[i] = Point2(std::cos(angle), std::sin(angle));
    const double la = Edge(a, i).norm(), lb = Edge(b, i).norm();
    length[i] = (1 - t) * la + t * lb;
    weight[i] = std::abs(la - lb);
    mean_length += length[i] / double(n);
  }
  // Closure: Σ (L_i + S_i) u_i = 0 with the least Σ S_i² / k_i gives S_i = −k_i u_iᵀ M⁻¹ E,
  // M = Σ k_i u_i u_iᵀ and E = Σ L_i u_i the gap left by the interpolated lengths.
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  Point2 gap = Point2::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    weight[i] = std::max(weight[i], 1e-3 * mean_length);
    m += weight[i] * direction[i] * direction[i].transpose();
    gap += length[i] * direction[i];
  }
  const Point2 multiplier = m.completeOrthogonalDecomposition().solve(gap);
  Polygon2 blended(n);
  blended[0] = Point2::Zero();
  for (std::size_t i = 0; i + 1 < n; ++i)
    blended[i + 1] =
        blended[i] + (length[i] - weight[i] * direction[i].dot(multiplier)) * direction[i];
  const Point2 shift = (1 - t) * Centroid(a) + t * Centroid(b) - Centroid(blended);
  for (Point2& p : blended) p += shift;
  return blended;
}

}  // namespace rayset::morph
