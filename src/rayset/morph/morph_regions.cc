#include "rayset/morph/morph_regions.h"

#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/morph/vertex_path_blending.h"

namespace rayset::morph {
namespace {

double Cross(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Sign of the turn a → b → c: +1 left, −1 right, 0 collinear.
int Orientation(const Point2& a, const Point2& b, const Point2& c) {
  const double v = Cross(b - a, c - a);
  return (v > 0) - (v < 0);
}

bool OnSegment(const Point2& p, const Point2& q, const Point2& r) {
  return r.x() >= std::min(p.x(), q.x()) && r.x() <= std::max(p.x(), q.x()) &&
         r.y() >= std::min(p.y(), q.y()) && r.y() <= std::max(p.y(), q.y());
}

// Closed segments pq and rs share at least one point.
bool SegmentsIntersect(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  const int o1 = Orientation(p, q, r), o2 = Orientation(p, q, s);
  const int o3 = Orientation(r, s, p), o4 = Orientation(r, s, q);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && OnSegment(p, q, r)) || (o2 == 0 && OnSegment(p, q, s)) ||
         (o3 == 0 && OnSegment(r, s, p)) || (o4 == 0 && OnSegment(r, s, q));
}

bool RingsIntersect(const Polygon2& u, const Polygon2& v) {
  for (std::size_t i = 0; i < u.size(); ++i)
    for (std::size_t j = 0; j < v.size(); ++j)
      if (SegmentsIntersect(u[i], u[(i + 1) % u.size()], v[j], v[(j + 1) % v.size()])) return true;
  return false;
}

Polygon2 Lerp(const Polygon2& a, const Polygon2& b, double t) {
  Polygon2 out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = (1 - t) * a[i] + t * b[i];
  return out;
}

// --- R.json parsing -----------------------------------------------------------------------

using nlohmann::json;

Point2 ParsePoint(const json& j, const std::string& where) {
  CheckInput(j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number(),
             "{}: a vertex must be [x, y], got {}", where, j.dump());
  return Point2(j[0].get<double>(), j[1].get<double>());
}

Polygon2 ParseRing(const json& j, const std::string& where) {
  CheckInput(j.is_array(), "{}: expected an array of [x, y] vertices", where);
  Polygon2 ring;
  for (const json& v : j) ring.push_back(ParsePoint(v, where));
  return ring;
}

const json& Member(const json& object, const char* key, const std::string& where) {
  CheckInput(object.contains(key), "{}: missing \"{}\"", where, key);
  return object.at(key);
}

MorphRegion ParseRegion(const json& j, const std::string& layer_where, int index) {
  CheckInput(j.is_object(), "{}: region {} is not an object", layer_where, index);
  MorphRegion region;
  region.name = fmt::format("#{}", index);
  if (j.contains("name")) {
    CheckInput(j["name"].is_string(), "{}: region {}: \"name\" must be a string", layer_where,
               index);
    region.name = j["name"].get<std::string>();
  }
  const std::string where = fmt::format("{} region '{}'", layer_where, region.name);
  if (j.contains("priority")) {
    CheckInput(j["priority"].is_number_integer(), "{}: \"priority\" must be an integer", where);
    region.priority = j["priority"].get<int>();
  }
  region.a.outline = ParseRing(Member(j, "a", where), where + " \"a\"");
  region.b.outline = ParseRing(Member(j, "b", where), where + " \"b\"");
  if (j.contains("holes")) {
    CheckInput(j["holes"].is_array(), "{}: \"holes\" must be an array", where);
    for (const json& hole : j["holes"]) {
      const std::string hole_where = where + " hole";
      CheckInput(hole.is_object(), "{}: a hole must be {{\"a\": [...], \"b\": [...]}}", where);
      region.a.holes.push_back(ParseRing(Member(hole, "a", hole_where), hole_where + " \"a\""));
      region.b.holes.push_back(ParseRing(Member(hole, "b", hole_where), hole_where + " \"b\""));
    }
  }
  if (j.contains("features")) {
    CheckInput(j["features"].is_array(), "{}: \"features\" must be an array", where);
    for (const json& feature : j["features"]) {
      const std::string f_where = where + " feature";
      CheckInput(feature.is_object(), "{}: a feature must be {{\"a\": [p, q], \"b\": [p, q]}}",
                 where);
      const Polygon2 a = ParseRing(Member(feature, "a", f_where), f_where + " \"a\"");
      const Polygon2 b = ParseRing(Member(feature, "b", f_where), f_where + " \"b\"");
      CheckInput(a.size() == 2 && b.size() == 2,
                 "{}: a feature is a segment of 2 points, got {} in A and {} in B", where, a.size(),
                 b.size());
      region.features_a.push_back({a[0], a[1]});
      region.features_b.push_back({b[0], b[1]});
    }
  }
  return region;
}

void ValidateRing(const Polygon2& a, const Polygon2& b, const std::string& where) {
  CheckInput(a.size() == b.size(), "{}: {} vertices in A but {} in B (vertices correspond)", where,
             a.size(), b.size());
  CheckInput(a.size() >= 3, "{}: {} vertices, a polygon needs at least 3", where, a.size());
  for (const auto* ring : {&a, &b}) {
    const char* image = ring == &a ? "A" : "B";
    for (std::size_t i = 0; i < ring->size(); ++i) {
      const Point2& v = (*ring)[i];
      CheckInput(std::isfinite(v.x()) && std::isfinite(v.y()), "{} in {}: vertex {} is not finite",
                 where, image, i);
      CheckInput(v != (*ring)[(i + 1) % ring->size()],
                 "{} in {}: vertices {} and {} coincide (zero-length edge)", where, image, i,
                 (i + 1) % ring->size());
    }
    CheckInput(!PolygonSelfIntersects(*ring), "{} in {}: the outline intersects itself", where,
               image);
  }
}

void ValidateShape(const PolygonWithHoles& shape, const char* image, const std::string& where) {
  for (std::size_t h = 0; h < shape.holes.size(); ++h) {
    const Polygon2& hole = shape.holes[h];
    CheckInput(!RingsIntersect(hole, shape.outline) && PolygonContains(shape.outline, hole[0]),
               "{} in {}: hole {} does not lie strictly inside the outline", where, image, h);
    for (std::size_t g = 0; g < h; ++g)
      CheckInput(!RingsIntersect(hole, shape.holes[g]) &&
                     !PolygonContains(shape.holes[g], hole[0]) &&
                     !PolygonContains(hole, shape.holes[g][0]),
                 "{} in {}: holes {} and {} overlap", where, image, g, h);
  }
}

}  // namespace

bool PolygonContains(const Polygon2& polygon, const Point2& point) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2 &u = polygon[i], &v = polygon[j];
    if ((u.y() > point.y()) != (v.y() > point.y())) {
      const double x = u.x() + (point.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y());
      if (point.x() < x) inside = !inside;
    }
  }
  return inside;
}

bool PolygonSelfIntersects(const Polygon2& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &p = polygon[i], &q = polygon[(i + 1) % n];
    // Adjacent edges share a vertex; they intersect elsewhere only when they fold back.
    const Point2& r = polygon[(i + 2) % n];
    if (Orientation(p, q, r) == 0 && (q - p).dot(r - q) < 0) return true;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // the closing edge is adjacent to the first
      if (SegmentsIntersect(p, q, polygon[j], polygon[(j + 1) % n])) return true;
    }
  }
  return false;
}

bool PolygonWithHoles::Contains(const Point2& point) const {
  if (!PolygonContains(outline, point)) return false;
  for (const Polygon2& hole : holes)
    if (PolygonContains(hole, point)) return false;
  return true;
}

std::vector<Segment2> PolygonWithHoles::BoundarySegments() const {
  std::vector<Segment2> segments;
  auto add_ring = [&](const Polygon2& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      segments.push_back({ring[i], ring[(i + 1) % ring.size()]});
  };
  add_ring(outline);
  for (const Polygon2& hole : holes) add_ring(hole);
  return segments;
}

PolygonWithHoles MorphRegion::ShapeAt(double t, OutlineBlend blend) const {
  auto ring_at = [&](const Polygon2& ring_a, const Polygon2& ring_b) {
    return blend == OutlineBlend::kLinear ? Lerp(ring_a, ring_b, t)
                                          : BlendPolygonVertexPaths(ring_a, ring_b, t);
  };
  PolygonWithHoles shape;
  shape.outline = ring_at(a.outline, b.outline);
  for (std::size_t h = 0; h < a.holes.size(); ++h)
    shape.holes.push_back(ring_at(a.holes[h], b.holes[h]));
  return shape;
}

std::vector<Segment2> MorphRegion::FeaturesAt(double t) const {
  std::vector<Segment2> features(features_a.size());
  for (std::size_t i = 0; i < features.size(); ++i)
    features[i] = {(1 - t) * features_a[i].p + t * features_b[i].p,
                   (1 - t) * features_a[i].q + t * features_b[i].q};
  return features;
}

int MorphRegions::NumRegions() const {
  int count = 0;
  for (const MorphLayer& layer : layers) count += int(layer.regions.size());
  return count;
}

bool MorphRegions::FillsFromBoth(int layer_index) const {
  return layers[layer_index].fill_from_both.value_or(layer_index + 1 == int(layers.size()));
}

MorphRegions ParseMorphRegions(const nlohmann::json& j) {
  CheckInput(j.is_object(), "expected a JSON object with \"layers\"");
  const json& layers = Member(j, "layers", "regions file");
  CheckInput(layers.is_array() && !layers.empty(), "\"layers\" must be a non-empty array");
  MorphRegions regions;
  for (std::size_t n = 0; n < layers.size(); ++n) {
    const json& lj = layers[n];
    CheckInput(lj.is_object() && lj.contains("name") && lj["name"].is_string(),
               "layer {} needs a string \"name\"", n);
    MorphLayer layer;
    layer.name = lj["name"].get<std::string>();
    const std::string where = fmt::format("layer '{}'", layer.name);
    if (lj.contains("fill_from_both")) {
      CheckInput(lj["fill_from_both"].is_boolean(), "{}: \"fill_from_both\" must be true or false",
                 where);
      layer.fill_from_both = lj["fill_from_both"].get<bool>();
    }
    if (lj.contains("regions")) {
      CheckInput(lj["regions"].is_array(), "{}: \"regions\" must be an array", where);
      for (std::size_t r = 0; r < lj["regions"].size(); ++r)
        layer.regions.push_back(ParseRegion(lj["regions"][r], where, int(r)));
    }
    regions.layers.push_back(std::move(layer));
  }
  // Regions may also be listed at the top level, each naming its layer.
  if (j.contains("regions")) {
    CheckInput(j["regions"].is_array(), "top-level \"regions\" must be an array");
    for (std::size_t r = 0; r < j["regions"].size(); ++r) {
      const json& rj = j["regions"][r];
      CheckInput(rj.is_object() && rj.contains("layer") && rj["layer"].is_string(),
                 "top-level region {} needs a string \"layer\"", r);
      const std::string name = rj["layer"].get<std::string>();
      auto it = std::find_if(regions.layers.begin(), regions.layers.end(),
                             [&](const MorphLayer& layer) { return layer.name == name; });
      CheckInput(it != regions.layers.end(), "top-level region {} names unknown layer '{}'", r,
                 name);
      it->regions.push_back(ParseRegion(rj, fmt::format("layer '{}'", name), int(r)));
    }
  }
  ValidateMorphRegions(regions);
  return regions;
}

MorphRegions ReadMorphRegions(const std::string& path) {
  std::ifstream in(path);
  CheckInput(bool(in), "{}: cannot open regions file", path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: malformed JSON ({})", path, e.what()));
  }
  try {
    return ParseMorphRegions(j);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
}

nlohmann::json MorphRegionsToJson(const MorphRegions& regions) {
  auto ring = [](const Polygon2& polygon) {
    json out = json::array();
    for (const Point2& v : polygon) out.push_back({v.x(), v.y()});
    return out;
  };
  auto segment = [](const Segment2& s) {
    return json::array({{s.p.x(), s.p.y()}, {s.q.x(), s.q.y()}});
  };
  json layers = json::array();
  for (const MorphLayer& layer : regions.layers) {
    json lj = {{"name", layer.name}, {"regions", json::array()}};
    if (layer.fill_from_both) lj["fill_from_both"] = *layer.fill_from_both;
    for (const MorphRegion& region : layer.regions) {
      json rj = {{"name", region.name},
                 {"priority", region.priority},
                 {"a", ring(region.a.outline)},
                 {"b", ring(region.b.outline)}};
      for (std::size_t h = 0; h < region.a.holes.size(); ++h)
        rj["holes"].push_back({{"a", ring(region.a.holes[h])}, {"b", ring(region.b.holes[h])}});
      for (std::size_t f = 0; f < region.features_a.size(); ++f)
        rj["features"].push_back(
            {{"a", segment(region.features_a[f])}, {"b", segment(region.features_b[f])}});
      lj["regions"].push_back(std::move(rj));
    }
    layers.push_back(std::move(lj));
  }
  return {{"layers", std::move(layers)}};
}

void ValidateMorphRegions(const MorphRegions& regions) {
  CheckInput(!regions.layers.empty(), "no layers");
  std::set<std::string> names;
  for (const MorphLayer& layer : regions.layers) {
    CheckInput(!layer.name.empty(), "a layer has an empty name");
    CheckInput(names.insert(layer.name).second, "two layers are named '{}'", layer.name);
    for (const MorphRegion& region : layer.regions) {
      const std::string where = fmt::format("layer '{}' region '{}'", layer.name, region.name);
      ValidateRing(region.a.outline, region.b.outline, where + " outline");
      CheckInput(region.a.holes.size() == region.b.holes.size(), "{}: {} holes in A but {} in B",
                 where, region.a.holes.size(), region.b.holes.size());
      for (std::size_t h = 0; h < region.a.holes.size(); ++h)
        ValidateRing(region.a.holes[h], region.b.holes[h], fmt::format("{} hole {}", where, h));
      ValidateShape(region.a, "A", where);
      ValidateShape(region.b, "B", where);
      CheckInput(region.features_a.size() == region.features_b.size(),
                 "{}: {} features in A but {} in B", where, region.features_a.size(),
                 region.features_b.size());
      for (std::size_t f = 0; f < region.features_a.size(); ++f)
        for (const Segment2& s : {region.features_a[f], region.features_b[f]})
          CheckInput(s.p.allFinite() && s.q.allFinite() && s.p != s.q,
                     "{}: feature {} needs two distinct finite points", where, f);
    }
  }
}

}  // namespace rayset::morph
