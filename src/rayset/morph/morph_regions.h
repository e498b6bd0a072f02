#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace rayset::morph {

// Continuous pixel coordinates (docs/conventions.md: pixel (i, j) covers [i, i+1) × [j, j+1)).
using Point2 = Eigen::Vector2d;
// A closed polygon; the edge from the last vertex back to the first is implied.
using Polygon2 = std::vector<Point2>;

// A directed line segment from p to q: a control feature of Beier–Neely warping [11].
struct Segment2 {
  Point2 p = Point2::Zero();
  Point2 q = Point2::Zero();
};

// A region of 4.3.1: the interior of an outline minus its holes. Holes lie inside the outline
// and do not touch it or each other (ValidateMorphRegions checks), so "inside" is the even–odd
// rule over all rings.
struct PolygonWithHoles {
  Polygon2 outline;
  std::vector<Polygon2> holes;

  bool Contains(const Point2& point) const;
  // Every edge of the outline and of the holes, in vertex order.
  std::vector<Segment2> BoundarySegments() const;
};

// The even–odd inside test of a single ring (a point on a horizontal line through a vertex is
// decided by the half-open rule ymin <= y < ymax, the same as the scanline of region_scanline.h).
bool PolygonContains(const Polygon2& polygon, const Point2& point);

// True when two non-adjacent edges of the ring intersect, or two adjacent edges overlap.
bool PolygonSelfIntersects(const Polygon2& polygon);

// How a region's outline and holes move from A to B (4.3.1).
enum class OutlineBlend {
  // (1 − t) a + t b per vertex: exact for parallel views, "easy to use".
  kLinear,
  // Sederberg et al.'s intrinsic blending of edge lengths and angles (vertex_path_blending.h),
  // for outlines that turn.
  kVertexPath,
};

// One region given in both reference images with corresponding vertices (4.3.1): `a` in image A
// (I_0), `b` in image B (I_1), and extra control features with local effect inside the region.
struct MorphRegion {
  std::string name;
  // A region has a higher priority than all the regions it covers (4.3.1).
  int priority = 0;
  PolygonWithHoles a;
  PolygonWithHoles b;
  std::vector<Segment2> features_a;
  std::vector<Segment2> features_b;

  // The region in the in-between frame at t (4.3.1), by default by linear interpolation of
  // corresponding vertices, (1 − t) a + t b; its features always linearly.
  PolygonWithHoles ShapeAt(double t, OutlineBlend blend = OutlineBlend::kLinear) const;
  std::vector<Segment2> FeaturesAt(double t) const;
};

// A layer L_n (4.3.2): a set of regions whose union is its support area A_n (Eq. 4-16).
struct MorphLayer {
  std::string name;
  std::vector<MorphRegion> regions;
  // Whether the hidden part of this layer in one reference is first taken from the other
  // reference where it is visible there, before the hierarchical fit fills the rest (as the sky
  // in 4.3.4). Unset: yes for the bottom layer, no for the others.
  std::optional<bool> fill_from_both;
};

// The regions of a morph, layers front first (L_0 is the front, L_N the background).
struct MorphRegions {
  std::vector<MorphLayer> layers;

  int NumRegions() const;
  bool FillsFromBoth(int layer_index) const;
};

// Reads the R.json format of docs/morph.md. Throws InputError with a one-line message naming
// the layer, the region and the problem: malformed JSON, missing or non-numeric coordinates,
// a region naming an unknown layer, and everything ValidateMorphRegions checks.
MorphRegions ParseMorphRegions(const nlohmann::json& json);
MorphRegions ReadMorphRegions(const std::string& path);
// The R.json form of `regions` (layers with their regions nested), which ParseMorphRegions reads
// back to the same regions.
nlohmann::json MorphRegionsToJson(const MorphRegions& regions);

// Throws InputError unless: there is at least one layer; layer names are unique and non-empty;
// each ring has at least 3 vertices, finite coordinates, the same number of vertices in A and
// B, no zero-length edge, and does not intersect itself; holes correspond one to one, lie inside
// their outline and touch neither it nor each other; features have two distinct points.
void ValidateMorphRegions(const MorphRegions& regions);

}  // namespace rayset::morph
