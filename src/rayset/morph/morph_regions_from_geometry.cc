#include "rayset/morph/morph_regions_from_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/morph/region_scanline.h"

namespace rayset::morph {
namespace {

Point2 ProjectPoint(const Vec3& point, const ScenePolygon& polygon, const PinholeCamera& view,
                    int view_index) {
  Vec2 pixel;
  CheckInput(view.Project(point, &pixel), "polygon '{}' has a point behind view {}", polygon.name,
             view_index);
  return pixel;
}

Polygon2 ProjectPolygon(const ScenePolygon& polygon, const PinholeCamera& view, int view_index) {
  Polygon2 projected;
  for (const Vec3& vertex : polygon.vertices)
    projected.push_back(ProjectPoint(vertex, polygon, view, view_index));
  return projected;
}

std::vector<Segment2> ProjectFeatures(const ScenePolygon& polygon, const PinholeCamera& view,
                                      int view_index) {
  std::vector<Segment2> projected;
  for (const auto& [p, q] : polygon.features)
    projected.push_back(
        {ProjectPoint(p, polygon, view, view_index), ProjectPoint(q, polygon, view, view_index)});
  return projected;
}

double SignedArea(const Polygon2& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % polygon.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return twice / 2;
}

// The polygon's plane as (unit normal n, offset d) with n · x = d; Newell's normal.
struct Plane {
  Vec3 normal;
  double offset;
};

Plane PlaneOf(const ScenePolygon& polygon) {
  Vec3 normal = Vec3::Zero();
  const std::vector<Vec3>& v = polygon.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) normal += v[i].cross(v[(i + 1) % v.size()]);
  CheckInput(normal.norm() > 0, "polygon '{}' has no area", polygon.name);
  normal.normalize();
  return {normal, normal.dot(v[0])};
}

// Distance along the ray to the plane (+inf when parallel).
double DistanceToPlane(const Plane& plane, const Ray& ray) {
  const double along = plane.normal.dot(ray.direction);
  if (along == 0) return std::numeric_limits<double>::infinity();
  return (plane.offset - plane.normal.dot(ray.origin)) / along;
}

// front_count[p][q]: pixels of the views where p and q overlap and p is the nearer.
using PairCounts = std::vector<std::vector<int>>;

void CountDepthOrder(const std::vector<ScenePolygon>& polygons, const std::vector<Plane>& planes,
                     const PinholeCamera& view, int view_index, PairCounts* front_count) {
  const int n = int(polygons.size()), width = view.width(), height = view.height();
  std::vector<ImageI32> masks;
  for (const ScenePolygon& polygon : polygons)
    masks.push_back(AssignRegionsByScanline({{ProjectPolygon(polygon, view, view_index), {}}}, {0},
                                            width, height));
  std::vector<int> covering;
  std::vector<double> distance(n);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      covering.clear();
      for (int p = 0; p < n; ++p)
        if (masks[p].at(x, y) == 0) covering.push_back(p);
      if (covering.size() < 2) continue;
      const Ray ray = view.PixelRay(x + 0.5, y + 0.5);
      for (int p : covering) distance[p] = DistanceToPlane(planes[p], ray);
      for (int p : covering) {
        for (int q : covering) {
          // Planes that meet on the boundary may tie there; a tie orders nothing.
          const double tolerance = 1e-9 * (std::abs(distance[p]) + std::abs(distance[q]));
          if (distance[p] < distance[q] - tolerance) ++(*front_count)[p][q];
        }
      }
    }
  }
}

}  // namespace

MorphRegions MorphRegionsFromPolygons(const std::vector<ScenePolygon>& polygons,
                                      const std::vector<PinholeCamera>& views) {
  CheckInput(!views.empty() && !polygons.empty(),
             "morph regions from geometry need at least one view and one polygon");
  const int n = int(polygons.size());
  std::vector<Plane> planes;
  for (const ScenePolygon& polygon : polygons) planes.push_back(PlaneOf(polygon));
  PairCounts front_count(n, std::vector<int>(n, 0));
  for (std::size_t v = 0; v < views.size(); ++v)
    CountDepthOrder(polygons, planes, views[v], int(v), &front_count);

  // The depth order as a graph "p is in front of q", then sorted front first (Kahn's algorithm,
  // lowest index first among the free ones, so the order is deterministic).
  std::vector<int> behind_count(n, 0);
  for (int p = 0; p < n; ++p) {
    for (int q = p + 1; q < n; ++q) {
      CheckInput(front_count[p][q] == 0 || front_count[q][p] == 0,
                 "polygons '{}' and '{}' are each in front of the other somewhere (they cross)",
                 polygons[p].name, polygons[q].name);
      if (front_count[p][q] > 0) ++behind_count[q];
      if (front_count[q][p] > 0) ++behind_count[p];
    }
  }
  std::vector<int> order, layer_of(n, 0);
  std::vector<bool> placed(n, false);
  while (int(order.size()) < n) {
    int next = 0;
    while (next < n && (placed[next] || behind_count[next] > 0)) ++next;
    CheckInput(next < n, "the depth order of the polygons has a cycle");
    placed[next] = true;
    order.push_back(next);
    for (int q = 0; q < n; ++q) {
      if (front_count[next][q] == 0) continue;
      --behind_count[q];
      layer_of[q] = std::max(layer_of[q], layer_of[next] + 1);
    }
  }

  MorphRegions regions;
  regions.layers.resize(*std::max_element(layer_of.begin(), layer_of.end()) + 1);
  for (std::size_t l = 0; l < regions.layers.size(); ++l) {
    regions.layers[l].name = fmt::format("depth {}", l);
    regions.layers[l].fill_from_both = true;
  }
  for (int rank = 0; rank < n; ++rank) {
    const int p = order[rank];
    MorphRegion region;
    region.name = polygons[p].name;
    region.priority = n - rank;
    region.a.outline = ProjectPolygon(polygons[p], views.front(), 0);
    region.b.outline = ProjectPolygon(polygons[p], views.back(), int(views.size()) - 1);
    region.features_a = ProjectFeatures(polygons[p], views.front(), 0);
    region.features_b = ProjectFeatures(polygons[p], views.back(), int(views.size()) - 1);
    CheckInput(SignedArea(region.a.outline) * SignedArea(region.b.outline) > 0,
               "polygon '{}' is mirrored between the first and the last view (it faces away from "
               "one of them)",
               polygons[p].name);
    regions.layers[layer_of[p]].regions.push_back(std::move(region));
  }
  ValidateMorphRegions(regions);
  return regions;
}

}  // namespace rayset::morph
