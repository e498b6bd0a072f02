#pragma once

#include <vector>

#include "rayset/morph/morph_regions.h"

namespace rayset::morph {

// Beier–Neely field morphing [11]: each pair of corresponding segments maps a point by keeping
// its coordinates (u along the segment, v in pixels across it); the maps are blended with weight
// w = (length^p / (a + dist))^b.
struct FieldWarpOptions {
  // a: the smaller, the more exactly points on a segment follow it (a > 0, in pixels). Small by
  // default so that a region's boundary segments hold its boundary (Eq. 4-15).
  double a_px = 0.01;
  // b: how fast a segment's influence falls off with distance (Beier and Neely use 0.5 to 2).
  double b = 2.0;
  // p: how much longer segments weigh more (0: all equal, 1: proportional to length).
  double p = 0.5;

  // Throws InputError unless a_px > 0, b >= 0 and p in [0, 1].
  void Check() const;
};

// The backward map of field morphing: for a point of the destination frame (where the segments
// are `destination`) the point of the source frame (where they are `source`). Segments shorter
// than 1e-9 px are ignored.
class FieldWarp {
 public:
  FieldWarp(const std::vector<Segment2>& destination, const std::vector<Segment2>& source,
            const FieldWarpOptions& options);
  Point2 Map(const Point2& x) const;

 private:
  struct Pair {
    Point2 p, d;           // destination segment: start and direction q − p
    double inv_len2;       // 1 / |d|²
    double inv_len;        // 1 / |d|
    Point2 p_src, d_src;   // source segment: start and direction
    Point2 perp_src;       // perpendicular of d_src, unit length
    double length_weight;  // |d|^p
  };
  std::vector<Pair> pairs_;
  FieldWarpOptions options_;
};

// The warp of 4.3.1 inside one region: Beier–Neely with the region's boundary segments plus its
// features, so that boundary points stay on the boundary; where a point of the destination
// region would still land outside the source region (possible far from the boundary of a
// non-convex region), it is moved to the nearest point inside, so that Eq. 4-15 holds:
// h ∈ R ⇒ W(h) ∈ R'. Used for points of the destination region only.
class RegionWarp {
 public:
  RegionWarp(const PolygonWithHoles& destination, const std::vector<Segment2>& destination_features,
             const PolygonWithHoles& source, const std::vector<Segment2>& source_features,
             const FieldWarpOptions& options);
  Point2 Map(const Point2& h) const;

 private:
  Point2 NearestInside(const Point2& x) const;

  FieldWarp warp_;
  PolygonWithHoles source_;
  std::vector<Segment2> source_boundary_;
  Point2 source_interior_point_;
};

}  // namespace rayset::morph
