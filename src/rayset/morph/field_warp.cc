#include "rayset/morph/field_warp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayset/core/error.h"

namespace rayset::morph {
namespace {

Point2 Perpendicular(const Point2& d) { return Point2(-d.y(), d.x()); }

// A point inside the shape: the midpoint of the widest inside span of a horizontal line.
Point2 FindInteriorPoint(const PolygonWithHoles& shape) {
  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  for (const Point2& v : shape.outline) {
    y_min = std::min(y_min, v.y());
    y_max = std::max(y_max, v.y());
  }
  const std::vector<Segment2> boundary = shape.BoundarySegments();
  for (double f : {0.5 + 1e-7, 0.25 + 1e-7, 0.75 + 1e-7, 0.1 + 1e-7, 0.9 + 1e-7}) {
    const double y = y_min + f * (y_max - y_min);
    std::vector<double> xs;
    for (const Segment2& s : boundary)
      if ((s.p.y() > y) != (s.q.y() > y))
        xs.push_back(s.p.x() + (y - s.p.y()) * (s.q.x() - s.p.x()) / (s.q.y() - s.p.y()));
    std::sort(xs.begin(), xs.end());
    double best_width = 0;
    Point2 best;
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      if (xs[k + 1] - xs[k] > best_width) {
        best_width = xs[k + 1] - xs[k];
        best = Point2(0.5 * (xs[k] + xs[k + 1]), y);
      }
    }
    if (best_width > 0 && shape.Contains(best)) return best;
  }
  throw InputError("a region has no interior (it is degenerate)");
}

}  // namespace

void FieldWarpOptions::Check() const {
  CheckInput(a_px > 0 && std::isfinite(a_px), "field warp a = {} px must be > 0", a_px);
  CheckInput(b >= 0 && std::isfinite(b), "field warp b = {} must be >= 0", b);
  CheckInput(p >= 0 && p <= 1, "field warp p = {} must lie in [0, 1]", p);
}

FieldWarp::FieldWarp(const std::vector<Segment2>& destination, const std::vector<Segment2>& source,
                     const FieldWarpOptions& options)
    : options_(options) {
  options.Check();
  CheckInput(destination.size() == source.size(), "{} destination segments but {} source",
             destination.size(), source.size());
  for (std::size_t i = 0; i < destination.size(); ++i) {
    const Point2 d = destination[i].q - destination[i].p;
    const Point2 d_src = source[i].q - source[i].p;
    const double len = d.norm(), len_src = d_src.norm();
    if (len < 1e-9 || len_src < 1e-9) continue;
    pairs_.push_back({destination[i].p, d, 1 / (len * len), 1 / len, source[i].p, d_src,
                      Perpendicular(d_src) / len_src, std::pow(len, options.p)});
  }
}

Point2 FieldWarp::Map(const Point2& x) const {
  if (pairs_.empty()) return x;
  Point2 displacement_sum = Point2::Zero();
  double weight_sum = 0;
  for (const Pair& s : pairs_) {
    // Beier–Neely: u along PQ (0 at P, 1 at Q), v the signed distance from the line in pixels.
    const Point2 xp = x - s.p;
    const double u = xp.dot(s.d) * s.inv_len2;
    const double v = xp.dot(Perpendicular(s.d)) * s.inv_len;
    const Point2 x_src = s.p_src + u * s.d_src + v * s.perp_src;
    const double dist = u < 0 ? xp.norm() : u > 1 ? (x - s.p - s.d).norm() : std::abs(v);
    const double weight = std::pow(s.length_weight / (options_.a_px + dist), options_.b);
    displacement_sum += weight * (x_src - x);
    weight_sum += weight;
  }
  return x + displacement_sum / weight_sum;
}

RegionWarp::RegionWarp(const PolygonWithHoles& destination,
                       const std::vector<Segment2>& destination_features,
                       const PolygonWithHoles& source, const std::vector<Segment2>& source_features,
                       const FieldWarpOptions& options)
    : warp_(
          [&] {
            // 4.3.1: all boundary segments of the region are control segments by default.
            std::vector<Segment2> segments = destination.BoundarySegments();
            segments.insert(segments.end(), destination_features.begin(),
                            destination_features.end());
            return segments;
          }(),
          [&] {
            std::vector<Segment2> segments = source.BoundarySegments();
            segments.insert(segments.end(), source_features.begin(), source_features.end());
            return segments;
          }(),
          options),
      source_(source),
      source_boundary_(source.BoundarySegments()),
      source_interior_point_(FindInteriorPoint(source)) {}

Point2 RegionWarp::Map(const Point2& h) const {
  const Point2 x = warp_.Map(h);
  // Eq. 4-15: h ∈ R_m ⇒ W(h) ∈ R_m'.
  return source_.Contains(x) ? x : NearestInside(x);
}

Point2 RegionWarp::NearestInside(const Point2& x) const {
  double best_dist2 = std::numeric_limits<double>::infinity();
  Point2 nearest = x, normal = Point2::Zero();
  for (const Segment2& s : source_boundary_) {
    const Point2 d = s.q - s.p;
    const double u = std::clamp((x - s.p).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const Point2 c = s.p + u * d;
    const double dist2 = (x - c).squaredNorm();
    if (dist2 < best_dist2) {
      best_dist2 = dist2;
      nearest = c;
      normal = Perpendicular(d).normalized();
    }
  }
  // Step off the boundary to whichever side is inside; at a reflex vertex step towards a point
  // known to be inside.
  for (double eps : {1e-3, 1e-6}) {
    for (const Point2& candidate :
         {Point2(nearest + eps * normal), Point2(nearest - eps * normal),
          Point2(nearest + eps * (source_interior_point_ - nearest).normalized())})
      if (source_.Contains(candidate)) return candidate;
  }
  return source_interior_point_;
}

}  // namespace rayset::morph
